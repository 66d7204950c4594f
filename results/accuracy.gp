# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:59:25Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" accuracy.gp
datafile = 'accuracy.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
on(s, v, c) = strcol('scene') eq s && strcol('variant') eq v ? column(c) : NaN
set multiplot title 'Accuracy versus time: Uniform Grid, 640x512, against Embree at depth 16 with every ray (PSNR capped at 100 dB)' font ',12'
set grid
unset key
set origin 0.0000,0.5050
set size 0.5000,0.4350
set title 'what each level buys: image error over depth'
set xlabel 'maximum recursion depth'
set ylabel 'PSNR vs reference (dB)'
set xtics 1
plot datafile using (on('spherebox', 'depth', 'depth')):(on('spherebox', 'depth', 'psnr_db')) with linespoints lw 2 pt 7 lc rgb '#d62728' notitle, \
     datafile using (on('eye', 'depth', 'depth')):(on('eye', 'depth', 'psnr_db')) with linespoints lw 2 pt 7 lc rgb '#17becf' notitle, \
     datafile using (on('forest', 'depth', 'depth')):(on('forest', 'depth', 'psnr_db')) with linespoints lw 2 pt 7 lc rgb '#8c564b' notitle
set origin 0.5000,0.5050
set size 0.5000,0.4350
set title 'what each level costs: render time over depth'
set ylabel 'time / time at depth 9 (95 % interval)'
plot datafile using (on('spherebox', 'depth', 'depth')):(on('spherebox', 'depth', 'time_vs_depth9_median')):(on('spherebox', 'depth', 'time_vs_depth9_lo')):(on('spherebox', 'depth', 'time_vs_depth9_hi')) with yerrorlines lw 2 pt 7 lc rgb '#d62728' notitle, \
     datafile using (on('eye', 'depth', 'depth')):(on('eye', 'depth', 'time_vs_depth9_median')):(on('eye', 'depth', 'time_vs_depth9_lo')):(on('eye', 'depth', 'time_vs_depth9_hi')) with yerrorlines lw 2 pt 7 lc rgb '#17becf' notitle, \
     datafile using (on('forest', 'depth', 'depth')):(on('forest', 'depth', 'time_vs_depth9_median')):(on('forest', 'depth', 'time_vs_depth9_lo')):(on('forest', 'depth', 'time_vs_depth9_hi')) with yerrorlines lw 2 pt 7 lc rgb '#8c564b' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4350
set title 'the cost of accuracy: error against time (depth 0 to 9)'
set xlabel 'time / time at depth 9 (95 % interval)'
set ylabel 'PSNR vs reference (dB)'
set xtics auto
plot datafile using (on('spherebox', 'depth', 'time_vs_depth9_median')):(on('spherebox', 'depth', 'psnr_db')):(on('spherebox', 'depth', 'time_vs_depth9_lo')):(on('spherebox', 'depth', 'time_vs_depth9_hi')) with xerrorlines lw 2 pt 7 lc rgb '#d62728' notitle, \
     datafile using (on('eye', 'depth', 'time_vs_depth9_median')):(on('eye', 'depth', 'psnr_db')):(on('eye', 'depth', 'time_vs_depth9_lo')):(on('eye', 'depth', 'time_vs_depth9_hi')) with xerrorlines lw 2 pt 7 lc rgb '#17becf' notitle, \
     datafile using (on('forest', 'depth', 'time_vs_depth9_median')):(on('forest', 'depth', 'psnr_db')):(on('forest', 'depth', 'time_vs_depth9_lo')):(on('forest', 'depth', 'time_vs_depth9_hi')) with xerrorlines lw 2 pt 7 lc rgb '#8c564b' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4350
set title 'each method at depth 9 against the defaults'
set xlabel 'time / time of the defaults (95 % interval)'
set ylabel 'PSNR gained (dB)'
set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2
set arrow 2 from graph 0, first 0 to graph 1, first 0 nohead dt 2
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
plot datafile using (on('spherebox', 'fixed offset', 'time_vs_base_median')):(on('spherebox', 'fixed offset', 'psnr_gain_db')):(on('spherebox', 'fixed offset', 'time_vs_base_lo')):(on('spherebox', 'fixed offset', 'time_vs_base_hi')) with xerrorbars pt 9 ps 1.4 lw 1.5 lc rgb '#d62728' notitle, \
     datafile using (on('spherebox', 'every ray', 'time_vs_base_median')):(on('spherebox', 'every ray', 'psnr_gain_db')):(on('spherebox', 'every ray', 'time_vs_base_lo')):(on('spherebox', 'every ray', 'time_vs_base_hi')) with xerrorbars pt 5 ps 1.4 lw 1.5 lc rgb '#d62728' notitle, \
     datafile using (on('spherebox', 'watertight', 'time_vs_base_median')):(on('spherebox', 'watertight', 'psnr_gain_db')):(on('spherebox', 'watertight', 'time_vs_base_lo')):(on('spherebox', 'watertight', 'time_vs_base_hi')) with xerrorbars pt 13 ps 1.4 lw 1.5 lc rgb '#d62728' notitle, \
     datafile using (on('eye', 'fixed offset', 'time_vs_base_median')):(on('eye', 'fixed offset', 'psnr_gain_db')):(on('eye', 'fixed offset', 'time_vs_base_lo')):(on('eye', 'fixed offset', 'time_vs_base_hi')) with xerrorbars pt 9 ps 1.4 lw 1.5 lc rgb '#17becf' notitle, \
     datafile using (on('eye', 'every ray', 'time_vs_base_median')):(on('eye', 'every ray', 'psnr_gain_db')):(on('eye', 'every ray', 'time_vs_base_lo')):(on('eye', 'every ray', 'time_vs_base_hi')) with xerrorbars pt 5 ps 1.4 lw 1.5 lc rgb '#17becf' notitle, \
     datafile using (on('eye', 'watertight', 'time_vs_base_median')):(on('eye', 'watertight', 'psnr_gain_db')):(on('eye', 'watertight', 'time_vs_base_lo')):(on('eye', 'watertight', 'time_vs_base_hi')) with xerrorbars pt 13 ps 1.4 lw 1.5 lc rgb '#17becf' notitle, \
     datafile using (on('forest', 'fixed offset', 'time_vs_base_median')):(on('forest', 'fixed offset', 'psnr_gain_db')):(on('forest', 'fixed offset', 'time_vs_base_lo')):(on('forest', 'fixed offset', 'time_vs_base_hi')) with xerrorbars pt 9 ps 1.4 lw 1.5 lc rgb '#8c564b' notitle, \
     datafile using (on('forest', 'every ray', 'time_vs_base_median')):(on('forest', 'every ray', 'psnr_gain_db')):(on('forest', 'every ray', 'time_vs_base_lo')):(on('forest', 'every ray', 'time_vs_base_hi')) with xerrorbars pt 5 ps 1.4 lw 1.5 lc rgb '#8c564b' notitle, \
     datafile using (on('forest', 'watertight', 'time_vs_base_median')):(on('forest', 'watertight', 'psnr_gain_db')):(on('forest', 'watertight', 'time_vs_base_lo')):(on('forest', 'watertight', 'time_vs_base_hi')) with xerrorbars pt 13 ps 1.4 lw 1.5 lc rgb '#8c564b' notitle
set origin 0,0
set size 1,0.0600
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
plot '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#d62728' title 'spherebox', '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#17becf' title 'eye', '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#8c564b' title 'forest', '+' using (-1):(-1) with points pt 9 ps 1.4 lc rgb '#333333' title 'fixed offset (depth 9)', '+' using (-1):(-1) with points pt 5 ps 1.4 lc rgb '#333333' title 'every ray (depth 9)', '+' using (-1):(-1) with points pt 13 ps 1.4 lc rgb '#333333' title 'watertight (depth 9)'
unset multiplot

