# commit eb52dfb; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-13T23:00:30Z
# gnuplot -e "set terminal pngcairo; set output 'x.png'" fig2_speedup.gp
datafile = 'results/fig2_speedup.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot layout 1,2 title 'Fig. 2: eye scene, depth 9 - measured on this CPU (solid) and modelled Cell SPEs (dashed)'
set xlabel 'workers (measured) / SPEs (modelled)'
set xtics 1
set xrange [0.8:6.2]
set grid
set key top left
set title 'speed-up over one worker'
set ylabel 'speed-up (x)'
set yrange [0:6.5]
plot x with lines dt 3 lc rgb '#555555' title 'linear', datafile using 'workers':(strcol('tracer') eq 'grid' ? column('measured_speedup') : NaN):'measured_speedup_min':'measured_speedup_max' with yerrorlines lw 2 pt 7 lc rgb '#1f77b4' title 'Uniform Grid (measured)', datafile using 'workers':(strcol('tracer') eq 'grid' ? column('modelled_speedup') : NaN) with linespoints dt 2 lw 2 pt 6 lc rgb '#1f77b4' title 'Uniform Grid (modelled)', datafile using 'workers':(strcol('tracer') eq 'hgrid' ? column('measured_speedup') : NaN):'measured_speedup_min':'measured_speedup_max' with yerrorlines lw 2 pt 7 lc rgb '#ff7f0e' title 'Hierarchical Grid (measured)', datafile using 'workers':(strcol('tracer') eq 'hgrid' ? column('modelled_speedup') : NaN) with linespoints dt 2 lw 2 pt 6 lc rgb '#ff7f0e' title 'Hierarchical Grid (modelled)', datafile using 'workers':(strcol('tracer') eq 'bih' ? column('measured_speedup') : NaN):'measured_speedup_min':'measured_speedup_max' with yerrorlines lw 2 pt 7 lc rgb '#2ca02c' title 'BIH (4x4 packets) (measured)', datafile using 'workers':(strcol('tracer') eq 'bih' ? column('modelled_speedup') : NaN) with linespoints dt 2 lw 2 pt 6 lc rgb '#2ca02c' title 'BIH (4x4 packets) (modelled)'
set title 'render time'
set ylabel 'render time (ms, log scale)'
set logscale y
set yrange [*:*]
set key top right
plot datafile using 'workers':(strcol('tracer') eq 'grid' ? column('measured_ms') : NaN):'measured_ms_min':'measured_ms_max' with yerrorlines lw 2 pt 7 lc rgb '#1f77b4' title 'Uniform Grid (measured)', datafile using 'workers':(strcol('tracer') eq 'grid' ? column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt 6 lc rgb '#1f77b4' title 'Uniform Grid (modelled Cell)', datafile using 'workers':(strcol('tracer') eq 'hgrid' ? column('measured_ms') : NaN):'measured_ms_min':'measured_ms_max' with yerrorlines lw 2 pt 7 lc rgb '#ff7f0e' title 'Hierarchical Grid (measured)', datafile using 'workers':(strcol('tracer') eq 'hgrid' ? column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt 6 lc rgb '#ff7f0e' title 'Hierarchical Grid (modelled Cell)', datafile using 'workers':(strcol('tracer') eq 'bih' ? column('measured_ms') : NaN):'measured_ms_min':'measured_ms_max' with yerrorlines lw 2 pt 7 lc rgb '#2ca02c' title 'BIH (4x4 packets) (measured)', datafile using 'workers':(strcol('tracer') eq 'bih' ? column('modelled_cell_ms') : NaN) with linespoints dt 2 lw 2 pt 6 lc rgb '#2ca02c' title 'BIH (4x4 packets) (modelled Cell)'
unset multiplot

