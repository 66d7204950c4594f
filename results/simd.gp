# commit 7628a22; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-25T01:04:43Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" simd.gp
datafile = 'simd.csv'
$sp_0_0_0 << EOD
4 1 1 1
8 1.03752 1.02151 1.059
16 1.03378 1.01768 1.08097
EOD
$sp_0_0_1 << EOD
4 1 1 1
8 1.03853 1.00751 1.08101
16 1.03526 0.995405 1.09749
EOD
$sp_0_0_2 << EOD
4 1 1 1
8 1.13419 1.10273 1.19297
16 1.16396 1.1409 1.1761
EOD
$sp_0_0_3 << EOD
4 1 1 1
8 1.23761 1.19858 1.32918
16 1.18539 1.15682 1.28073
EOD
$sp_0_0_4 << EOD
4 1 1 1
8 1.25541 1.20829 1.30637
16 1.23173 1.19559 1.2667
EOD
$sp_0_1_0 << EOD
4 1 1 1
8 1.0236 1.01695 1.04798
16 1.05224 1.02251 1.06395
EOD
$sp_0_1_1 << EOD
4 1 1 1
8 1.04059 1.02794 1.05206
16 1.05294 1.01841 1.0682
EOD
$sp_0_1_2 << EOD
4 1 1 1
8 1.07031 1.05764 1.08624
16 1.07501 1.061 1.08538
EOD
$sp_0_1_3 << EOD
4 1 1 1
8 1.21288 1.18218 1.27361
16 1.17874 1.16455 1.20131
EOD
$sp_0_1_4 << EOD
4 1 1 1
8 1.28347 1.27005 1.31724
16 1.48219 1.4368 1.51068
EOD
$sp_1_0_0 << EOD
4 1 1 1
8 1.05927 1.00347 1.09728
16 1.04921 0.991308 1.09386
EOD
$sp_1_0_1 << EOD
4 1 1 1
8 1.07088 1.05177 1.10963
16 1.04327 0.994092 1.10788
EOD
$sp_1_0_2 << EOD
4 1 1 1
8 1.10304 1.05767 1.13592
16 1.09897 1.07702 1.11867
EOD
$sp_1_0_3 << EOD
4 1 1 1
8 1.1522 1.1418 1.185
16 1.09046 1.06185 1.11656
EOD
$sp_1_0_4 << EOD
4 1 1 1
8 1.17908 1.16043 1.20381
16 1.15083 1.13135 1.16995
EOD
$sp_1_1_0 << EOD
4 1 1 1
8 1.12749 1.09224 1.17549
16 1.13014 1.11215 1.17894
EOD
$sp_1_1_1 << EOD
4 1 1 1
8 1.0697 1.02786 1.10247
16 1.0904 1.06489 1.10418
EOD
$sp_1_1_2 << EOD
4 1 1 1
8 1.11627 1.05729 1.13485
16 1.15225 1.12247 1.16017
EOD
$sp_1_1_3 << EOD
4 1 1 1
8 1.17521 1.1407 1.20915
16 1.11207 1.07809 1.15388
EOD
$sp_1_1_4 << EOD
4 1 1 1
8 1.18546 1.15617 1.22983
16 1.17316 1.13615 1.18372
EOD
$sp_2_0_0 << EOD
4 1 1 1
8 1.362 1.34041 1.37979
16 1.38515 1.35168 1.39886
EOD
$sp_2_0_1 << EOD
4 1 1 1
8 1.11802 1.07725 1.1676
16 1.09771 1.06935 1.17179
EOD
$sp_2_0_2 << EOD
4 1 1 1
8 1.14563 1.00968 1.18519
16 1.16091 1.10177 1.17994
EOD
$sp_2_0_3 << EOD
4 1 1 1
8 1.25432 1.20601 1.32821
16 1.21658 1.15889 1.25742
EOD
$sp_2_0_4 << EOD
4 1 1 1
8 1.23847 1.17921 1.41235
16 1.20573 1.18407 1.29842
EOD
$sp_2_1_0 << EOD
4 1 1 1
8 1.36512 1.33681 1.37327
16 1.38724 1.35882 1.40387
EOD
$sp_2_1_1 << EOD
4 1 1 1
8 1.07393 1.0599 1.10092
16 1.0655 1.03892 1.09535
EOD
$sp_2_1_2 << EOD
4 1 1 1
8 1.15176 1.10321 1.22318
16 1.13689 1.11378 1.17222
EOD
$sp_2_1_3 << EOD
4 1 1 1
8 1.22394 1.20517 1.2505
16 1.1746 1.15397 1.1957
EOD
$sp_2_1_4 << EOD
4 1 1 1
8 1.27421 1.21831 1.39262
16 1.20739 1.1695 1.30979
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

