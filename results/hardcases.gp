# commit 097eb75; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T06:31:11Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" hardcases.gp
datafile = 'hardcases.csv'
set termoption noenhanced
$esc_grid_0 << EOD
0 38714 124.313
1 38159 127.653
2 26666 144.286
3 7160 176.312
4 2580 2477.11
EOD
$esc_grid_1 << EOD
0 0.1 123.164
1 0.1 132.977
2 0.1 144.563
3 0.1 197.623
4 0.1 3157.25
EOD
$esc_hgrid_0 << EOD
0 38714 138.42
1 38159 144.395
2 26666 147.614
3 7160 188.94
4 2580 2496
EOD
$esc_hgrid_1 << EOD
0 0.1 136.833
1 0.1 144.102
2 0.1 148.675
3 0.1 210.036
4 0.1 3172.73
EOD
$esc_bih_0 << EOD
0 39227 538.229
1 38610 543.391
2 26994 530.504
3 7177 511.665
4 2586 473.109
EOD
$esc_bih_1 << EOD
0 0.1 544.205
1 0.1 554.703
2 0.1 538.934
3 0.1 516.754
4 0.1 488.103
EOD
$esc_embree_0 << EOD
0 48970 95.0791
1 47717 95.458
2 31360 92.4836
3 13072 94.3773
4 104296 81.0193
EOD
$esc_embree_1 << EOD
0 502 107.578
1 436 109.329
2 147 105.906
3 0.1 108.39
4 0.1 99.5959
EOD
$esc_embree16_0 << EOD
0 48970 83.3881
1 47717 82.47
2 31360 80.9988
3 13072 80.4344
4 104296 72.6057
EOD
$esc_embree16_1 << EOD
0 502 97.5708
1 436 97.3707
2 147 94.9328
3 0.1 94.2913
4 0.1 87.4235
EOD
$off_scaled_0 << EOD
1e-07 1e-07 1e-07
1e-06 1e-07 1e-07
1e-05 1e-07 1e-07
0.0001 1e-07 1e-07
0.001 1e-07 1
EOD
$off_fixed_0 << EOD
1e-06 0.499388 1e-07
1e-05 1e-07 1e-07
0.0001 1e-07 1e-07
0.001 1e-07 1e-07
0.01 1e-07 0.290573
EOD
$off_scaled_1 << EOD
1e-07 1e-07 1e-07
1e-06 1e-07 1e-07
1e-05 1e-07 1
0.0001 1e-07 1
0.001 1e-07 1
EOD
$off_fixed_1 << EOD
1e-06 0.492697 1e-07
1e-05 0.492697 1e-07
0.0001 0.492697 1e-07
0.001 1e-07 1e-07
0.01 1.9e-05 0.225886
EOD
$extreme << EOD
-0.10 0 2.25972
0.10 1 0.977426
0.90 0 0.87015
1.10 1 0.915094
1.90 0 0.666627
2.10 1 2.08883
2.90 0 1.00055
3.10 1 2.66876
3.90 0 0.793483
4.10 1 0.681423
EOD
set multiplot layout 2,2 title 'Hard cases (ours): 1000000 rays a point, 2 workers' font ',12'
set grid
set key top left font ',8'
set title 'escapes from a closed sphere of radius 1'
set xtics ('0' 0, '100' 1, '10000' 2, '150000' 3, '1e+06' 4)
set xlabel 'distance of the centre from the origin'
set xrange [-0.2:4.2]
set logscale y
set yrange [0.05:*]
set ylabel 'escapes per million rays (0 at 0.1)'
plot $esc_grid_0 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#1f77b4' title 'grid moller-trumbore', \
     $esc_grid_1 using 1:2 with linespoints lw 2 dt 2 pt 6 lc rgb '#1f77b4' title 'grid watertight', \
     $esc_hgrid_0 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#ff7f0e' title 'hgrid moller-trumbore', \
     $esc_hgrid_1 using 1:2 with linespoints lw 2 dt 2 pt 6 lc rgb '#ff7f0e' title 'hgrid watertight', \
     $esc_bih_0 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#2ca02c' title 'bih moller-trumbore', \
     $esc_bih_1 using 1:2 with linespoints lw 2 dt 2 pt 6 lc rgb '#2ca02c' title 'bih watertight', \
     $esc_embree_0 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#7f7f7f' title 'embree default', \
     $esc_embree_1 using 1:2 with linespoints lw 2 dt 2 pt 6 lc rgb '#7f7f7f' title 'embree robust', \
     $esc_embree16_0 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#9467bd' title 'embree16 default', \
     $esc_embree16_1 using 1:2 with linespoints lw 2 dt 2 pt 6 lc rgb '#9467bd' title 'embree16 robust'
set title 'offsets: acne and leaks (grid, Moller-Trumbore)'
set xrange [*:*]
set xtics auto
set format x '%.0e'
set logscale x
set xlabel 'epsilon (scaled: of |P| + extent; fixed: world units)'
set yrange [5e-8:1e3]
set format y '%g'
set ylabel 'share of secondary rays (0 at 1e-7)'
plot $off_scaled_0 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#1f77b4' title 'scaled, acne at 100', \
     $off_scaled_0 using 1:3 with linespoints lw 2 dt 2 pt 7 lc rgb '#1f77b4' title 'scaled, leak at 100', \
     $off_fixed_0 using 1:2 with linespoints lw 2 dt 1 pt 5 lc rgb '#d62728' title 'fixed, acne at 100', \
     $off_fixed_0 using 1:3 with linespoints lw 2 dt 2 pt 5 lc rgb '#d62728' title 'fixed, leak at 100', \
     $off_scaled_1 using 1:2 with linespoints lw 2 dt 1 pt 7 lc rgb '#6baed6' title 'scaled, acne at 10000', \
     $off_scaled_1 using 1:3 with linespoints lw 2 dt 2 pt 7 lc rgb '#6baed6' title 'scaled, leak at 10000', \
     $off_fixed_1 using 1:2 with linespoints lw 2 dt 1 pt 5 lc rgb '#ff9896' title 'fixed, acne at 10000', \
     $off_fixed_1 using 1:3 with linespoints lw 2 dt 2 pt 5 lc rgb '#ff9896' title 'fixed, leak at 10000'
set title 'ns per ray, escape rays (radius 1)'
unset logscale
set format x '%g'
set xtics ('0' 0, '100' 1, '10000' 2, '150000' 3, '1e+06' 4)
set xlabel 'distance of the centre from the origin'
set xrange [-0.2:4.2]
set yrange [0:*]
set ylabel 'ns per ray (wall)'
plot $esc_grid_0 using 1:3 with linespoints lw 2 dt 1 pt 7 lc rgb '#1f77b4' notitle, \
     $esc_grid_1 using 1:3 with linespoints lw 2 dt 2 pt 6 lc rgb '#1f77b4' notitle, \
     $esc_hgrid_0 using 1:3 with linespoints lw 2 dt 1 pt 7 lc rgb '#ff7f0e' notitle, \
     $esc_hgrid_1 using 1:3 with linespoints lw 2 dt 2 pt 6 lc rgb '#ff7f0e' notitle, \
     $esc_bih_0 using 1:3 with linespoints lw 2 dt 1 pt 7 lc rgb '#2ca02c' notitle, \
     $esc_bih_1 using 1:3 with linespoints lw 2 dt 2 pt 6 lc rgb '#2ca02c' notitle, \
     $esc_embree_0 using 1:3 with linespoints lw 2 dt 1 pt 7 lc rgb '#7f7f7f' notitle, \
     $esc_embree_1 using 1:3 with linespoints lw 2 dt 2 pt 6 lc rgb '#7f7f7f' notitle, \
     $esc_embree16_0 using 1:3 with linespoints lw 2 dt 1 pt 7 lc rgb '#9467bd' notitle, \
     $esc_embree16_1 using 1:3 with linespoints lw 2 dt 2 pt 6 lc rgb '#9467bd' notitle
set title 'extreme rays: slowest chunk of 4096, against ordinary rays'
set xtics ('grid' 0, 'hgrid' 1, 'bih' 2, 'embree' 3, 'embree16' 4)
set xlabel ''
set xrange [-0.5:*]
set yrange [0:*]
set ylabel 'slowest chunk: extreme / ordinary'
plot $extreme using 1:($2 == 0 ? $3 : NaN) with points pt 7 ps 1.5 lc rgb '#444444' title 'Moller-Trumbore / default', \
    $extreme using 1:($2 == 1 ? $3 : NaN) with points pt 6 ps 1.5 lw 2 lc rgb '#444444' title 'watertight / robust', \
    10 with lines dt 2 lc rgb '#d62728' title 'bound (ours)'
unset multiplot

