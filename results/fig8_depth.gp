# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:53:19Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" fig8_depth.gp
datafile = 'fig8_depth.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot layout 1,2 title 'Fig. 8: spherebox, 1280x1024, render time over recursion depth'
set xlabel 'maximum recursion depth (0 = ray casting)'
set xtics 1
set xrange [-0.3:9.3]
set grid
set key top left font ',9'
set yrange [0:*]
set title 'measured on this CPU, 2 workers (medians, 95 % intervals)'
set ylabel 'render time (ms)'
plot datafile using 'depth':(strcol('tracer') eq 'grid' ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorlines lw 2 pt 5 lc rgb '#1f77b4' title 'Uniform Grid', datafile using 'depth':(strcol('tracer') eq 'hgrid' ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorlines lw 2 pt 7 lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using 'depth':(strcol('tracer') eq 'bih' ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorlines lw 2 pt 9 lc rgb '#2ca02c' title 'BIH (4x4 packets)', datafile using 'depth':(strcol('tracer') eq 'embree' ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorlines lw 2 pt 11 lc rgb '#7f7f7f' title 'Embree (single rays)'
set title 'modelled Cell time, 6 SPEs (cost model)'
set ylabel 'modelled render time (ms)'
plot datafile using 'depth':(strcol('tracer') eq 'grid' ? column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt 5 lc rgb '#1f77b4' title 'Uniform Grid (modelled)', datafile using 'depth':(strcol('tracer') eq 'hgrid' ? column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt 7 lc rgb '#ff7f0e' title 'Hierarchical Grid (modelled)', datafile using 'depth':(strcol('tracer') eq 'bih' ? column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt 9 lc rgb '#2ca02c' title 'BIH (4x4 packets) (modelled)'
unset multiplot

