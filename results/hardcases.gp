# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T09:03:00Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" hardcases.gp
datafile = 'hardcases.csv'
set termoption noenhanced
$esc_grid_0 << EOD
0 38714 145.76
1 38159 141.152
2 26666 151.116
3 7160 204.194
4 2580 2734.42
EOD
$esc_grid_1 << EOD
0 0.1 141.61
1 0.1 143.601
2 0.1 158.5
3 0.1 227.453
4 0.1 3459.55
EOD
$esc_hgrid_0 << EOD
0 38714 156.424
1 38159 155.949
2 26666 165.283
3 7160 215.999
4 2580 2726.14
EOD
$esc_hgrid_1 << EOD
0 0.1 157.793
1 0.1 155.327
2 0.1 169.855
3 0.1 237.823
4 0.1 3462.6
EOD
$esc_bih_0 << EOD
0 39227 563.505
1 38610 559.692
2 26994 559.833
3 7177 563.544
4 2586 518.327
EOD
$esc_bih_1 << EOD
0 0.1 563.87
1 0.1 568.84
2 0.1 581.425
3 0.1 574.25
4 0.1 521.706
EOD
$esc_embree_0 << EOD
0 48970 89.1136
1 47717 90.4603
2 31360 91.3147
3 13072 95.1661
4 104296 82.7595
EOD
$esc_embree_1 << EOD
0 502 104.149
1 436 106.906
2 147 107.225
3 0.1 107.445
4 0.1 101.173
EOD
$esc_embree16_0 << EOD
0 48970 81.616
1 47717 82.2403
2 31360 83.5657
3 13072 88.5686
4 104296 75.3421
EOD
$esc_embree16_1 << EOD
0 502 97.6254
1 436 97.0622
2 147 101.446
3 0.1 101.61
4 0.1 95.5607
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
-0.10 0 1.49252
0.10 1 0.7577
0.90 0 0.592984
1.10 1 0.815406
1.90 0 1.13745
2.10 1 2.40244
2.90 0 0.765771
3.10 1 2.5596
3.90 0 1.59964
4.10 1 1.97915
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

