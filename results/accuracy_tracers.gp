# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:59:25Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" accuracy_tracers.gp
datafile = 'accuracy.csv'
set termoption noenhanced
$p0_0_0 << EOD
1 52.4351 1 1
EOD
$p0_0_1 << EOD
1.04399 54.9107 1.03162 1.05685
EOD
$p0_0_2 << EOD
0.998586 41.1919 0.978631 1.00818
EOD
$p0_1_0 << EOD
1.09319 52.4351 1.07811 1.10762
EOD
$p0_1_1 << EOD
1.13868 54.9107 1.1172 1.16659
EOD
$p0_1_2 << EOD
1.09012 41.1919 1.05289 1.10852
EOD
$p0_2_0 << EOD
1.11576 52.4351 1.1011 1.13552
EOD
$p0_2_1 << EOD
1.16038 54.9107 1.14 1.1794
EOD
$p0_2_2 << EOD
1.11452 41.1919 1.10089 1.12893
EOD
$p1_0_0 << EOD
1 69.159 1 1
EOD
$p1_0_1 << EOD
1.08496 69.1591 1.07256 1.10739
EOD
$p1_0_2 << EOD
1.00054 62.3489 0.987532 1.00601
EOD
$p1_1_0 << EOD
0.977859 69.159 0.971579 0.993246
EOD
$p1_1_1 << EOD
1.03828 69.1591 1.00382 1.04112
EOD
$p1_1_2 << EOD
0.980443 62.3489 0.96193 1.006
EOD
$p1_2_0 << EOD
0.661784 69.159 0.644945 0.670017
EOD
$p1_2_1 << EOD
0.690176 69.1591 0.686304 0.708233
EOD
$p1_2_2 << EOD
0.657196 62.3489 0.651851 0.666544
EOD
$p2_0_0 << EOD
1 73.3077 1 1
EOD
$p2_0_1 << EOD
1.2457 73.9546 1.23154 1.25511
EOD
$p2_0_2 << EOD
1.00701 50.996 0.987886 1.02613
EOD
$p2_1_0 << EOD
0.238928 73.3077 0.234542 0.246157
EOD
$p2_1_1 << EOD
0.247297 73.9546 0.244625 0.252016
EOD
$p2_1_2 << EOD
0.238381 50.996 0.229012 0.244817
EOD
$p2_2_0 << EOD
0.118472 73.3077 0.115746 0.122258
EOD
$p2_2_1 << EOD
0.122903 73.9546 0.121106 0.126259
EOD
$p2_2_2 << EOD
0.118084 50.996 0.114283 0.130748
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

