# commit 097eb75; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T06:27:56Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" accuracy_tracers.gp
datafile = 'accuracy.csv'
set termoption noenhanced
$p0_0_0 << EOD
1 52.4351 1 1
EOD
$p0_0_1 << EOD
1.03639 54.9107 1.01619 1.06468
EOD
$p0_0_2 << EOD
0.990909 41.1919 0.967152 0.99952
EOD
$p0_1_0 << EOD
1.08693 52.4351 1.05744 1.10005
EOD
$p0_1_1 << EOD
1.14077 54.9107 1.12226 1.18144
EOD
$p0_1_2 << EOD
1.08135 41.1919 1.05151 1.11114
EOD
$p0_2_0 << EOD
1.11736 52.4351 1.07572 1.13805
EOD
$p0_2_1 << EOD
1.15768 54.9107 1.09262 1.1818
EOD
$p0_2_2 << EOD
1.11243 41.1919 1.05953 1.14318
EOD
$p1_0_0 << EOD
1 69.159 1 1
EOD
$p1_0_1 << EOD
1.09908 69.1591 1.06699 1.1136
EOD
$p1_0_2 << EOD
0.992483 62.3489 0.984076 1.01657
EOD
$p1_1_0 << EOD
0.987613 69.159 0.978294 0.995185
EOD
$p1_1_1 << EOD
1.03183 69.1591 1.01608 1.04522
EOD
$p1_1_2 << EOD
0.977145 62.3489 0.960299 1.0115
EOD
$p1_2_0 << EOD
0.655324 69.159 0.645804 0.673632
EOD
$p1_2_1 << EOD
0.686686 69.1591 0.678538 0.70188
EOD
$p1_2_2 << EOD
0.648884 62.3489 0.640004 0.680531
EOD
$p2_0_0 << EOD
1 73.3077 1 1
EOD
$p2_0_1 << EOD
1.26247 73.9546 1.24194 1.27797
EOD
$p2_0_2 << EOD
1.00781 50.996 0.988479 1.01289
EOD
$p2_1_0 << EOD
0.231935 73.3077 0.228178 0.2412
EOD
$p2_1_1 << EOD
0.243354 73.9546 0.236791 0.253812
EOD
$p2_1_2 << EOD
0.235906 50.996 0.232288 0.244786
EOD
$p2_2_0 << EOD
0.119015 73.3077 0.112159 0.123511
EOD
$p2_2_1 << EOD
0.123016 73.9546 0.119436 0.125376
EOD
$p2_2_2 << EOD
0.11758 50.996 0.113489 0.121412
EOD
set multiplot title 'What accuracy costs: every tracer at depth 9, 640x512, against Embree at depth 16 with every ray (PSNR capped at 100 dB)' font ',11'
set grid
unset key
set xlabel 'time / grid defaults (95 % interval)'
set ylabel 'PSNR (dB)'
set offsets graph 0.08, graph 0.08, graph 0.1, graph 0.1
set origin 0.0000,0.0800
set size 0.3333,0.8500
set title 'spherebox'
plot $p0_0_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p0_0_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p0_0_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p0_1_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p0_1_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p0_1_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p0_2_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle, \
     $p0_2_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle, \
     $p0_2_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle
set origin 0.3333,0.0800
set size 0.3333,0.8500
set title 'eye'
plot $p1_0_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p1_0_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p1_0_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p1_1_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p1_1_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p1_1_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p1_2_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle, \
     $p1_2_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle, \
     $p1_2_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle
set origin 0.6667,0.0800
set size 0.3333,0.8500
set title 'forest'
plot $p2_0_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p2_0_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p2_0_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#1f77b4' notitle, \
     $p2_1_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p2_1_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p2_1_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#ff7f0e' notitle, \
     $p2_2_0 using 1:2:3:4 with xerrorbars pt 7 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle, \
     $p2_2_1 using 1:2:3:4 with xerrorbars pt 9 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle, \
     $p2_2_2 using 1:2:3:4 with xerrorbars pt 5 ps 1.5 lw 1.5 lc rgb '#2ca02c' notitle
set origin 0,0
set size 1,0.0700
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
plot '+' using (-1):(-1) with points pt 7 ps 1.4 lc rgb '#1f77b4' title 'grid', '+' using (-1):(-1) with points pt 7 ps 1.4 lc rgb '#ff7f0e' title 'hgrid', '+' using (-1):(-1) with points pt 7 ps 1.4 lc rgb '#2ca02c' title 'bih', '+' using (-1):(-1) with points pt 7 ps 1.4 lc rgb '#333333' title 'defaults', '+' using (-1):(-1) with points pt 9 ps 1.4 lc rgb '#333333' title 'watertight', '+' using (-1):(-1) with points pt 5 ps 1.4 lc rgb '#333333' title 'fixed offset'
unset multiplot

