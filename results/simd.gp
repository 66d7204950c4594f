# commit 3bcd491; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-25T00:29:16Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" simd.gp
datafile = 'simd.csv'
$sp_0_0_0 << EOD
4 1 1 1
8 1.0288 0.999598 1.05558
16 0.921182 0.905954 0.936939
EOD
$sp_0_0_1 << EOD
4 1 1 1
8 1.03066 1.02029 1.08709
16 0.938373 0.896536 0.970016
EOD
$sp_0_0_2 << EOD
4 1 1 1
8 1.13338 1.09176 1.14908
16 1.14971 1.11832 1.17476
EOD
$sp_0_0_3 << EOD
4 1 1 1
8 1.24727 1.22151 1.29567
16 1.20365 1.15112 1.25053
EOD
$sp_0_0_4 << EOD
4 1 1 1
8 1.24431 1.20172 1.26478
16 1.2292 1.2 1.26469
EOD
$sp_0_1_0 << EOD
4 1 1 1
8 1.03183 1.01434 1.0707
16 0.985614 0.968399 1.00381
EOD
$sp_0_1_1 << EOD
4 1 1 1
8 1.0388 1.02679 1.0659
16 0.966088 0.952973 0.983853
EOD
$sp_0_1_2 << EOD
4 1 1 1
8 1.06863 1.03776 1.09518
16 1.07 1.0594 1.07727
EOD
$sp_0_1_3 << EOD
4 1 1 1
8 1.23434 1.1923 1.25791
16 1.17339 1.11983 1.19915
EOD
$sp_0_1_4 << EOD
4 1 1 1
8 1.30741 1.23082 1.32926
16 1.464 1.44569 1.52951
EOD
$sp_1_0_0 << EOD
4 1 1 1
8 1.04639 1.0262 1.1055
16 1.03321 0.96942 1.11962
EOD
$sp_1_0_1 << EOD
4 1 1 1
8 1.03193 0.992215 1.11393
16 1.0324 0.987362 1.08528
EOD
$sp_1_0_2 << EOD
4 1 1 1
8 1.1019 1.09079 1.24848
16 1.09712 1.05326 1.13241
EOD
$sp_1_0_3 << EOD
4 1 1 1
8 1.15458 1.14331 1.1804
16 1.09141 1.06988 1.12671
EOD
$sp_1_0_4 << EOD
4 1 1 1
8 1.1643 0.990359 1.19558
16 1.14329 1.11266 1.1639
EOD
$sp_1_1_0 << EOD
4 1 1 1
8 1.15453 1.12153 1.16306
16 1.16832 1.10202 1.19756
EOD
$sp_1_1_1 << EOD
4 1 1 1
8 1.10111 1.08344 1.12149
16 1.08674 1.07152 1.1019
EOD
$sp_1_1_2 << EOD
4 1 1 1
8 1.11642 1.11504 1.17404
16 1.15463 1.12955 1.1908
EOD
$sp_1_1_3 << EOD
4 1 1 1
8 1.18414 1.16167 1.21262
16 1.11317 1.09698 1.13656
EOD
$sp_1_1_4 << EOD
4 1 1 1
8 1.20457 1.13554 1.25511
16 1.18813 1.15062 1.25236
EOD
$sp_2_0_0 << EOD
4 1 1 1
8 1.37737 1.36426 1.40662
16 1.41111 1.39242 1.45207
EOD
$sp_2_0_1 << EOD
4 1 1 1
8 1.06973 1.01855 1.08641
16 1.00839 0.962134 1.02726
EOD
$sp_2_0_2 << EOD
4 1 1 1
8 1.12435 1.03304 1.1969
16 1.16714 1.02703 1.22338
EOD
$sp_2_0_3 << EOD
4 1 1 1
8 1.22109 1.14149 1.30147
16 1.1899 1.17221 1.24526
EOD
$sp_2_0_4 << EOD
4 1 1 1
8 1.23866 1.21022 1.26736
16 1.20736 1.1685 1.22498
EOD
$sp_2_1_0 << EOD
4 1 1 1
8 1.3818 1.35396 1.41995
16 1.40611 1.37645 1.44763
EOD
$sp_2_1_1 << EOD
4 1 1 1
8 1.07168 1.05846 1.10475
16 1.03433 0.978934 1.05827
EOD
$sp_2_1_2 << EOD
4 1 1 1
8 1.13878 1.12052 1.20824
16 1.15629 1.10999 1.1846
EOD
$sp_2_1_3 << EOD
4 1 1 1
8 1.24021 1.19915 1.26147
16 1.17264 1.14392 1.22859
EOD
$sp_2_1_4 << EOD
4 1 1 1
8 1.24782 1.23374 1.37871
16 1.19916 1.0427 1.23136
EOD
set termoption noenhanced
set multiplot title 'SIMD width (ours): speed-up over 4 lanes (Embree dashed: over sse4.2), 640x512, 2 workers; medians, 95 % intervals' font ',11'
set logscale x 2
set xrange [3.4:19]
set xtics (4, 8, 16)
set grid
unset key
set origin 0.0000,0.6500
set size 0.5000,0.2900
set title 'spherebox, depth 0' font ',9'
set ylabel 'speed-up'
set xlabel 'lanes (Embree: sse4.2, avx2, avx512)'
plot $sp_0_0_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $sp_0_0_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $sp_0_0_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $sp_0_0_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $sp_0_0_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $sp_0_0_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $sp_0_0_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f' dt 2, $sp_0_0_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $sp_0_0_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' dt 2, $sp_0_0_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', 1 with lines lc rgb '#888888' dt 3
set origin 0.5000,0.6500
set size 0.5000,0.2900
set title 'spherebox, depth 9' font ',9'
set ylabel 'speed-up'
set xlabel 'lanes (Embree: sse4.2, avx2, avx512)'
plot $sp_0_1_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $sp_0_1_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $sp_0_1_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $sp_0_1_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $sp_0_1_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $sp_0_1_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $sp_0_1_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f' dt 2, $sp_0_1_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $sp_0_1_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' dt 2, $sp_0_1_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', 1 with lines lc rgb '#888888' dt 3
set origin 0.0000,0.3600
set size 0.5000,0.2900
set title 'eye, depth 0' font ',9'
set ylabel 'speed-up'
set xlabel 'lanes (Embree: sse4.2, avx2, avx512)'
plot $sp_1_0_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $sp_1_0_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $sp_1_0_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $sp_1_0_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $sp_1_0_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $sp_1_0_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $sp_1_0_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f' dt 2, $sp_1_0_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $sp_1_0_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' dt 2, $sp_1_0_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', 1 with lines lc rgb '#888888' dt 3
set origin 0.5000,0.3600
set size 0.5000,0.2900
set title 'eye, depth 9' font ',9'
set ylabel 'speed-up'
set xlabel 'lanes (Embree: sse4.2, avx2, avx512)'
plot $sp_1_1_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $sp_1_1_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $sp_1_1_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $sp_1_1_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $sp_1_1_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $sp_1_1_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $sp_1_1_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f' dt 2, $sp_1_1_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $sp_1_1_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' dt 2, $sp_1_1_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', 1 with lines lc rgb '#888888' dt 3
set origin 0.0000,0.0700
set size 0.5000,0.2900
set title 'forest, depth 0' font ',9'
set ylabel 'speed-up'
set xlabel 'lanes (Embree: sse4.2, avx2, avx512)'
plot $sp_2_0_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $sp_2_0_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $sp_2_0_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $sp_2_0_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $sp_2_0_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $sp_2_0_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $sp_2_0_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f' dt 2, $sp_2_0_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $sp_2_0_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' dt 2, $sp_2_0_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', 1 with lines lc rgb '#888888' dt 3
set origin 0.5000,0.0700
set size 0.5000,0.2900
set title 'forest, depth 9' font ',9'
set ylabel 'speed-up'
set xlabel 'lanes (Embree: sse4.2, avx2, avx512)'
plot $sp_2_1_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $sp_2_1_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $sp_2_1_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $sp_2_1_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $sp_2_1_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $sp_2_1_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $sp_2_1_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f' dt 2, $sp_2_1_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $sp_2_1_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd' dt 2, $sp_2_1_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', 1 with lines lc rgb '#888888' dt 3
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
plot '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#1f77b4' title 'Uniform Grid', '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#ff7f0e' title 'Hierarchical Grid', '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#2ca02c' title 'BIH (4x4 packets)', '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#7f7f7f' title 'Embree (single rays)', '+' using (-1):(-1) with linespoints lw 2 pt 7 lc rgb '#9467bd' title 'Embree (16-wide packets)'
unset multiplot

