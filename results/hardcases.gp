# commit c7e4584; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T06:47:42Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" hardcases.gp
datafile = 'hardcases.csv'
set termoption noenhanced
$esc_grid_0 << EOD
0 38714 125.905
1 38159 135.275
2 26666 155.877
3 7160 188.418
4 2580 2448.63
EOD
$esc_grid_1 << EOD
0 0.1 125.201
1 0.1 142.853
2 0.1 169.828
3 0.1 209.178
4 0.1 3130.52
EOD
$esc_hgrid_0 << EOD
0 38714 135.985
1 38159 160.959
2 26666 170.095
3 7160 199.153
4 2580 2465.08
EOD
$esc_hgrid_1 << EOD
0 0.1 138.455
1 0.1 159.284
2 0.1 178.661
3 0.1 220.545
4 0.1 3121.95
EOD
$esc_bih_0 << EOD
0 39227 566.692
1 38610 568.553
2 26994 611.969
3 7177 541.773
4 2586 479.559
EOD
$esc_bih_1 << EOD
0 0.1 554.58
1 0.1 584.491
2 0.1 633.153
3 0.1 534.954
4 0.1 465.58
EOD
$esc_embree_0 << EOD
0 48970 87.7338
1 47717 94.3776
2 31360 97.97
3 13072 93.1387
4 104296 78.7364
EOD
$esc_embree_1 << EOD
0 502 105.612
1 436 111.167
2 147 111.687
3 0.1 107.071
4 0.1 96.5621
EOD
$esc_embree16_0 << EOD
0 48970 84.7319
1 47717 81.4986
2 31360 94.2383
3 13072 87.5891
4 104296 79.5382
EOD
$esc_embree16_1 << EOD
0 502 101.053
1 436 102.618
2 147 113.685
3 0.1 98.2573
4 0.1 87.596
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
-0.10 0 2.11507
0.10 1 1.44707
0.90 0 0.831914
1.10 1 0.978142
1.90 0 1.55254
2.10 1 1.55098
2.90 0 1.0477
3.10 1 0.975104
3.90 0 2.02419
4.10 1 3.93179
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

