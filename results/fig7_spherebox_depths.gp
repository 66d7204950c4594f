# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:49:53Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" fig7_spherebox_depths.gp
datafile = 'fig7_spherebox_depths.csv'
set termoption noenhanced
set multiplot title 'Fig. 7: spherebox (Uniform Grid), 1280x1024, at recursion depth 0 (ray casting), 1, 2 and 9' font ',12'
unset key
unset tics
unset border
set size ratio -1
set lmargin 1
set rmargin 1
set tmargin 2
set bmargin 1
set origin 0.0000,0.4700
set size 0.5000,0.4700
set title 'depth 0 (ray casting): 1310720 rays, 10.0 dB vs depth 9'
plot 'images/fig7_spherebox_depth0.png' binary filetype=png with rgbimage
set origin 0.5000,0.4700
set size 0.5000,0.4700
set title 'depth 1: 2227390 rays, 17.7 dB vs depth 9'
plot 'images/fig7_spherebox_depth1.png' binary filetype=png with rgbimage
set origin 0.0000,0.0000
set size 0.5000,0.4700
set title 'depth 2: 2714266 rays, 25.0 dB vs depth 9'
plot 'images/fig7_spherebox_depth2.png' binary filetype=png with rgbimage
set origin 0.5000,0.0000
set size 0.5000,0.4700
set title 'depth 9: 3381625 rays, the reference'
plot 'images/fig7_spherebox_depth9.png' binary filetype=png with rgbimage
unset multiplot

