# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:47:30Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" fig2_speedup.gp
datafile = 'fig2_speedup.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot layout 1,3 title 'Fig. 2: eye, depth 9 - measured on this CPU cores (medians, 95 % intervals) and modelled Cell SPEs'
set xtics 1
set xrange [0.7:6.3]
set grid
set key top left font ',9'
set title 'measured speed-up'
set xlabel 'workers'
set ylabel 'speed-up over one worker (x)'
set yrange [0:*]
plot x with lines dt 3 lc rgb '#555555' title 'linear', datafile using (column('workers')+-0.06):(strcol('tracer') eq 'grid' && column('measured') > 0 ? column('speedup_median') : NaN):'speedup_lo':'speedup_hi' with yerrorlines lw 2 pt 7 lc rgb '#1f77b4' title 'Uniform Grid', datafile using (column('workers')+0.00):(strcol('tracer') eq 'hgrid' && column('measured') > 0 ? column('speedup_median') : NaN):'speedup_lo':'speedup_hi' with yerrorlines lw 2 pt 7 lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (column('workers')+0.06):(strcol('tracer') eq 'bih' && column('measured') > 0 ? column('speedup_median') : NaN):'speedup_lo':'speedup_hi' with yerrorlines lw 2 pt 7 lc rgb '#2ca02c' title 'BIH (4x4 packets)'
set title 'modelled Cell (cost model): efficiency'
set xlabel 'SPEs'
set ylabel 'speed-up / SPEs (%)'
set yrange [*:100.5]
plot datafile using 'workers':(strcol('tracer') eq 'grid' ? 100*column('modelled_speedup')/column('workers') : NaN) with linespoints dt 2 lw 2 pt 4 ps 1.3 lc rgb '#1f77b4' title 'Uniform Grid (modelled)', datafile using 'workers':(strcol('tracer') eq 'hgrid' ? 100*column('modelled_speedup')/column('workers') : NaN) with linespoints dt 3 lw 2 pt 6 ps 1.3 lc rgb '#ff7f0e' title 'Hierarchical Grid (modelled)', datafile using 'workers':(strcol('tracer') eq 'bih' ? 100*column('modelled_speedup')/column('workers') : NaN) with linespoints dt 4 lw 2 pt 8 ps 1.3 lc rgb '#2ca02c' title 'BIH (4x4 packets) (modelled)'
set title 'measured render time'
set xlabel 'workers'
set ylabel 'render time (ms, log scale)'
set logscale y
set yrange [*:*]
set key top right
plot datafile using (column('workers')+-0.06):(strcol('tracer') eq 'grid' && column('measured') > 0 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorlines lw 2 pt 7 lc rgb '#1f77b4' title 'Uniform Grid', datafile using (column('workers')+0.00):(strcol('tracer') eq 'hgrid' && column('measured') > 0 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorlines lw 2 pt 7 lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (column('workers')+0.06):(strcol('tracer') eq 'bih' && column('measured') > 0 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorlines lw 2 pt 7 lc rgb '#2ca02c' title 'BIH (4x4 packets)'
unset multiplot

