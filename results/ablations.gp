# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:57:24Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" ablations.gp
datafile = 'ablations.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot title 'Ablations: gain from each optimisation (switch off -> on), 1280x1024, depth 9' font ',12'
set style fill solid 0.85 border -1
set boxwidth 0.12
set grid ytics
set xrange [-0.5:4.5]
unset key
set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lc rgb 'black'
set xtics ("spherebox\nUniform Grid" 0, "eye\nUniform Grid" 1, "forest\nUniform Grid" 2, "eye\nHier. Grid" 3, "forest\nHier. Grid" 4) font ',9'
set origin 0.0000,0.5400
set size 1.0000,0.4000
set title 'measured on this CPU (median of per-round gains, bars: its interval)'
set ylabel 'gain (%)'
plot datafile using (column('group')+(-0.35)):(column('switch_index')==0 ? column('gain_pct_median') : NaN) with boxes lc rgb '#1f77b4' notitle, datafile using (column('group')+(-0.35)):(column('switch_index')==0 ? column('gain_pct_median') : NaN):'gain_pct_lo':'gain_pct_hi' with yerrorbars pt -1 lc rgb 'black' notitle, datafile using (column('group')+(-0.21)):(column('switch_index')==1 ? column('gain_pct_median') : NaN) with boxes lc rgb '#ff7f0e' notitle, datafile using (column('group')+(-0.21)):(column('switch_index')==1 ? column('gain_pct_median') : NaN):'gain_pct_lo':'gain_pct_hi' with yerrorbars pt -1 lc rgb 'black' notitle, datafile using (column('group')+(-0.07)):(column('switch_index')==2 ? column('gain_pct_median') : NaN) with boxes lc rgb '#2ca02c' notitle, datafile using (column('group')+(-0.07)):(column('switch_index')==2 ? column('gain_pct_median') : NaN):'gain_pct_lo':'gain_pct_hi' with yerrorbars pt -1 lc rgb 'black' notitle, datafile using (column('group')+(0.07)):(column('switch_index')==3 ? column('gain_pct_median') : NaN) with boxes lc rgb '#9467bd' notitle, datafile using (column('group')+(0.07)):(column('switch_index')==3 ? column('gain_pct_median') : NaN):'gain_pct_lo':'gain_pct_hi' with yerrorbars pt -1 lc rgb 'black' notitle, datafile using (column('group')+(0.21)):(column('switch_index')==4 ? column('gain_pct_median') : NaN) with boxes lc rgb '#8c564b' notitle, datafile using (column('group')+(0.21)):(column('switch_index')==4 ? column('gain_pct_median') : NaN):'gain_pct_lo':'gain_pct_hi' with yerrorbars pt -1 lc rgb 'black' notitle, datafile using (column('group')+(0.35)):(column('switch_index')==5 ? column('gain_pct_median') : NaN) with boxes lc rgb '#e377c2' notitle, datafile using (column('group')+(0.35)):(column('switch_index')==5 ? column('gain_pct_median') : NaN):'gain_pct_lo':'gain_pct_hi' with yerrorbars pt -1 lc rgb 'black' notitle, 20 with lines dt 2 lc rgb '#1f77b4' notitle, 10 with lines dt 2 lc rgb '#ff7f0e' notitle, 7 with lines dt 3 lc rgb '#2ca02c' notitle, 1 with lines dt 3 lc rgb '#2ca02c' notitle
set origin 0.0000,0.1400
set size 1.0000,0.4000
set title 'modelled Cell time (cost model)'
set ylabel 'modelled gain (%)'
plot datafile using (column('group')+(-0.35)):(column('switch_index')==0 ? column('modelled_gain_pct') : NaN) with boxes lc rgb '#1f77b4' notitle, datafile using (column('group')+(-0.21)):(column('switch_index')==1 ? column('modelled_gain_pct') : NaN) with boxes lc rgb '#ff7f0e' notitle, datafile using (column('group')+(-0.07)):(column('switch_index')==2 ? column('modelled_gain_pct') : NaN) with boxes lc rgb '#2ca02c' notitle, datafile using (column('group')+(0.07)):(column('switch_index')==3 ? column('modelled_gain_pct') : NaN) with boxes lc rgb '#9467bd' notitle, datafile using (column('group')+(0.21)):(column('switch_index')==4 ? column('modelled_gain_pct') : NaN) with boxes lc rgb '#8c564b' notitle, datafile using (column('group')+(0.35)):(column('switch_index')==5 ? column('modelled_gain_pct') : NaN) with boxes lc rgb '#e377c2' notitle, 20 with lines dt 2 lc rgb '#1f77b4' notitle, 10 with lines dt 2 lc rgb '#ff7f0e' notitle, 7 with lines dt 3 lc rgb '#2ca02c' notitle, 1 with lines dt 3 lc rgb '#2ca02c' notitle
set origin 0,0
set size 1,0.1300
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset title
unset logscale
unset arrow
unset offsets
set xrange [0:1]
set yrange [0:1]
set key center center horizontal font ',10' samplen 2
plot '+' using (-1):(-1) with boxes lc rgb '#1f77b4' title 'micro-cache (3.5)', '+' using (-1):(-1) with boxes lc rgb '#ff7f0e' title 'loop unrolling (3.6)', '+' using (-1):(-1) with boxes lc rgb '#2ca02c' title 'direct secondary intersection (3.7)', '+' using (-1):(-1) with boxes lc rgb '#9467bd' title 'empty-block skipping (ours)', '+' using (-1):(-1) with boxes lc rgb '#8c564b' title 'cell boxes (ours)', '+' using (-1):(-1) with boxes lc rgb '#e377c2' title 'walk-on (ours)', '+' using (-1):(-1) with lines dt 2 lc rgb '#1f77b4' title 'paper: micro-cache about 20 %', '+' using (-1):(-1) with lines dt 2 lc rgb '#ff7f0e' title 'paper: unrolling about 10 %', '+' using (-1):(-1) with lines dt 3 lc rgb '#2ca02c' title 'paper: direct secondary 1-7 %', '+' using (-1):(-1):(0):(0) with vectors nohead lc rgb 'black' title 'interval of the measured gain'
unset multiplot

