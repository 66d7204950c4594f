# commit eb52dfb; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-13T23:15:08Z
# gnuplot -e "set terminal pngcairo; set output 'x.png'" accuracy.gp
datafile = 'results/accuracy.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot layout 2,2 title 'Accuracy versus time: Uniform Grid, 1280x1024, against Embree at depth 16 with every ray' font ',12'
set grid
set key font ',9'
set title 'image error over depth (PSNR capped at 100 dB)'
set xlabel 'maximum recursion depth'
set ylabel 'PSNR vs reference (dB)'
set xtics 1
set key bottom right
plot datafile using 'depth':(strcol('scene') eq 'spherebox' && strcol('variant') eq 'default' ? column('psnr_db') : NaN) with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'spherebox', datafile using 'depth':(strcol('scene') eq 'eye' && strcol('variant') eq 'default' ? column('psnr_db') : NaN) with linespoints lw 2 pt 7 lc rgb '#2ca02c' title 'eye', datafile using 'depth':(strcol('scene') eq 'forest' && strcol('variant') eq 'default' ? column('psnr_db') : NaN) with linespoints lw 2 pt 7 lc rgb '#d62728' title 'forest'
set title 'render time over depth'
set xlabel 'maximum recursion depth'
set ylabel 'render time (ms, log scale)'
set logscale y
set key bottom right
plot datafile using 'depth':(strcol('scene') eq 'spherebox' && strcol('variant') eq 'default' ? column('render_ms') : NaN) with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'spherebox', datafile using 'depth':(strcol('scene') eq 'eye' && strcol('variant') eq 'default' ? column('render_ms') : NaN) with linespoints lw 2 pt 7 lc rgb '#2ca02c' title 'eye', datafile using 'depth':(strcol('scene') eq 'forest' && strcol('variant') eq 'default' ? column('render_ms') : NaN) with linespoints lw 2 pt 7 lc rgb '#d62728' title 'forest'
set title 'accuracy versus time (points: depth 0..9)'
set xlabel 'render time (ms, log scale)'
set ylabel 'PSNR vs reference (dB)'
unset logscale y
set logscale x
set xtics auto
set key top left Left reverse
plot datafile using 'render_ms':(strcol('scene') eq 'spherebox' && strcol('variant') eq 'default' ? column('psnr_db') : NaN) with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'spherebox', datafile using 'render_ms':(strcol('scene') eq 'eye' && strcol('variant') eq 'default' ? column('psnr_db') : NaN) with linespoints lw 2 pt 7 lc rgb '#2ca02c' title 'eye', datafile using 'render_ms':(strcol('scene') eq 'forest' && strcol('variant') eq 'default' ? column('psnr_db') : NaN) with linespoints lw 2 pt 7 lc rgb '#d62728' title 'forest'
unset logscale x
set title 'methods at depth 9: time against the defaults'
set xlabel ''
set ylabel 'render time change (%)'
set style fill solid 0.85 border -1
set boxwidth 0.25
set xrange [-0.5:2.5]
set xtics ('spherebox' 0, 'eye' 1, 'forest' 2)
set key top left Left reverse
set offsets 0,0,graph 0.3,0
plot datafile using (column('scene_index')+(-1)*0.27):(strcol('variant') eq 'offset_fixed' ? column('time_vs_depth9_pct') : NaN) with boxes lc rgb '#8c564b' title 'fixed offset', datafile using (column('scene_index')+(0)*0.27):(strcol('variant') eq 'all_rays' ? column('time_vs_depth9_pct') : NaN) with boxes lc rgb '#e377c2' title 'every ray', datafile using (column('scene_index')+(1)*0.27):(strcol('variant') eq 'watertight' ? column('time_vs_depth9_pct') : NaN) with boxes lc rgb '#17becf' title 'watertight test'
unset multiplot

