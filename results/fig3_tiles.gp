# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:48:17Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" fig3_tiles.gp
datafile = 'fig3_tiles.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot title 'Fig. 3: eye, Uniform Grid, 1280x1024, depth 9'
set grid ytics
set key top left horizontal maxrows 2
set xrange [-0.6:9.6]
set xtics rotate by -30 nomirror
set lmargin 10
set rmargin 3
set origin 0,0.44
set size 1,0.51
set title 't(tile) / t(32x32) a round: measured median and 95 % interval (2 workers); modelled Cell'
set ylabel 'time / time of 32x32'
set yrange [0.8967:1.1800]
set object 1 rect from graph 0, first 0.97087 to graph 1, first 1.03000 fc rgb '#e4e4e4' fs solid 1.0 noborder behind
set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead dt 2 lc rgb '#555555'
plot datafile using ($0):(strcol('family') eq 'square' ? column('ratio_to_32x32_median') : NaN):'ratio_to_32x32_lo':'ratio_to_32x32_hi':xtic(strcol('tile')) with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#1f77b4' title 'squares, measured', '' using ($0):(strcol('family') eq '1280-pixel block' ? column('ratio_to_32x32_median') : NaN):'ratio_to_32x32_lo':'ratio_to_32x32_hi':xtic(strcol('tile')) with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#d62728' title '1280-pixel blocks, measured', NaN with boxes fs solid 1.0 noborder lc rgb '#e4e4e4' title 'within 3 % (claim margin)', '' using ($0+0.15):'modelled_ratio_to_32x32' with points pt 13 ps 1.5 lc rgb '#222222' title 'modelled Cell, 6 SPEs'
unset object 1
unset arrow 1
set origin 0,0
set size 1,0.44
set offsets 0,0,graph 0.3,0
set xlabel 'tile width x height (pixels)'
set title 'render time (ms): measured median, bars its 95 % interval; modelled Cell time as points'
set ylabel 'render time (ms)'
set yrange [0:*]
set style fill solid 0.75 border -1
set boxwidth 0.6
plot datafile using ($0):(strcol('family') eq 'square' ? column('render_ms_median') : NaN):xtic(strcol('tile')) with boxes lc rgb '#1f77b4' title 'squares, measured', '' using ($0):(strcol('family') eq '1280-pixel block' ? column('render_ms_median') : NaN):xtic(strcol('tile')) with boxes lc rgb '#d62728' title '1280-pixel blocks, measured', '' using ($0):'render_ms_median':'render_ms_lo':'render_ms_hi' with yerrorbars pt 0 lw 1.5 lc rgb '#000000' notitle, '' using ($0):'modelled_cell_ms' with points pt 13 ps 1.5 lc rgb '#222222' title 'modelled Cell, 6 SPEs'
unset multiplot

