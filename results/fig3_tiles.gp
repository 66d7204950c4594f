# commit eb52dfb; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-13T23:01:11Z
# gnuplot -e "set terminal pngcairo; set output 'x.png'" fig3_tiles.gp
datafile = 'results/fig3_tiles.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot layout 2,1 title 'Fig. 3: eye, Uniform Grid, 1280x1024, depth 9'
set style fill solid 0.8 border -1
set boxwidth 0.7
set grid ytics
set key top left horizontal
set yrange [0:*]
set offsets 0,0,graph 0.2,0
set xrange [-0.6:9.6]
set xtics rotate by -30 nomirror
set xlabel 'tile width x height (pixels)'
set title 'measured on this CPU: 2 workers (median, bars min-max)'
set ylabel 'render time (ms)'
plot datafile using 0:(strcol('family') eq 'square' ? column('render_ms') : NaN):xtic(1) with boxes lc rgb '#1f77b4' title 'square tiles', '' using 0:(strcol('family') ne 'square' ? column('render_ms') : NaN):xtic(1) with boxes lc rgb '#d62728' title 'blocks of 1280 pixels', '' using 0:'render_ms_min':(0):(column('render_ms_max')-column('render_ms_min')) with vectors nohead lc rgb 'black' notitle
set title 'modelled Cell time: 6 SPEs at 3.2 GHz (cost model)'
set ylabel 'modelled render time (ms)'
unset key
plot datafile using 0:(strcol('family') eq 'square' ? column('modelled_cell_ms') : NaN):xtic(1) with boxes lc rgb '#1f77b4' title 'square tiles', '' using 0:(strcol('family') ne 'square' ? column('modelled_cell_ms') : NaN):xtic(1) with boxes lc rgb '#d62728' title 'blocks of 1280 pixels'
unset multiplot

