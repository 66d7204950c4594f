# commit 1414a56; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T09:22:11Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" scaling.gp
datafile = 'scaling.csv'
$b1_0_0 << EOD
50016 24.1634 17.3795 44.5313
200152 69.0429 53.2515 81.3042
801488 95.0666 92.8044 125.586
3200096 272.825 223.954 469
EOD
$bn_0_0 << EOD
50016 21.7284
200152 65.5866
801488 110.036
3200096 183.433
EOD
$r9_0_0 << EOD
50016 106.35 102.565 132.551
200152 152.09 126.219 167.679
801488 156.279 147.733 184.542
3200096 169.556 167.367 174.012
EOD
$r0_0_0 << EOD
50016 37.7654
200152 53.7082
801488 53.3006
3200096 50.5167
EOD
$by_0_0 << EOD
50016 261.415
200152 214.296
801488 96.4139
3200096 61.3631
EOD
$pk_0_0 << EOD
50016 324.709
200152 271.85
801488 116.514
3200096 75.048
EOD
$pc_0_0 << EOD
50016 5.17939
200152 6.70038
801488 17.1363
3200096 51.1446
EOD
$b1_0_1 << EOD
50016 23.2563 17.8722 44.1611
200152 88.2957 70.6412 123.822
801488 245.278 229.074 277.649
3200096 2403.15 1863.73 2743.97
EOD
$bn_0_1 << EOD
50016 25.3718
200152 88.777
801488 244.276
3200096 1382.42
EOD
$r9_0_1 << EOD
50016 131.825 113.587 148.273
200152 169.5 137.286 178.606
801488 182.773 163.419 197.794
3200096 156.677 153.851 162.799
EOD
$r0_0_1 << EOD
50016 45.7614
200152 50.848
801488 55.4737
3200096 46.8992
EOD
$by_0_1 << EOD
50016 284.834
200152 218.146
801488 151.64
3200096 200.309
EOD
$pk_0_1 << EOD
50016 452.463
200152 492.17
801488 191.041
3200096 227.623
EOD
$pc_0_1 << EOD
50016 5.17939
200152 6.68002
801488 9.1308
3200096 6.6133
EOD
$b1_0_2 << EOD
50016 9.52366 9.23961 11.3733
200152 38.7793 37.1225 41.3072
801488 185.127 168.426 201.144
3200096 1758.83 1593.87 1992.17
EOD
$bn_0_2 << EOD
50016 10.5919
200152 40.6088
801488 178.65
3200096 1505.21
EOD
$r9_0_2 << EOD
50016 153.559 134.029 167.623
200152 183.336 170.13 213.736
801488 253.019 209.559 280.501
3200096 217.444 215.624 225.941
EOD
$r0_0_2 << EOD
50016 20.461
200152 23.2949
801488 35.4162
3200096 34.3449
EOD
$by_0_2 << EOD
50016 64.5553
200152 64.949
801488 64.8868
3200096 64.9066
EOD
$pk_0_2 << EOD
50016 164.525
200152 224.495
801488 165.222
3200096 153.88
EOD
$pc_0_2 << EOD
50016 1.65506
200152 1.65322
801488 1.65716
3200096 1.65595
EOD
$b1_0_3 << EOD
50016 16.1088 11.712 22.5365
200152 68.4087 50.0839 72.2657
801488 275.2 229.291 385.115
3200096 901.157 843.008 952.906
EOD
$bn_0_3 << EOD
50016 11.7745
200152 69.3113
801488 324.988
3200096 876.235
EOD
$r9_0_3 << EOD
50016 67.7459 58.8664 72.2755
200152 77.7813 74.2011 88.8098
801488 108.391 97.0856 132.48
3200096 99.2187 93.063 122.804
EOD
$r0_0_3 << EOD
50016 21.7868
200152 24.0927
801488 26.4699
3200096 23.5906
EOD
$by_0_3 << EOD
50016 114.897
200152 118.157
801488 116.031
3200096 113.534
EOD
$pk_0_3 << EOD
50016 189.502
200152 158.661
801488 152.763
3200096 146.478
EOD
$pc_0_3 << EOD
EOD
$b1_0_4 << EOD
50016 15.1511 11.2829 16.8934
200152 65.2517 48.9276 69.3254
801488 305.073 237.064 326.262
3200096 909.546 828.073 952.338
EOD
$bn_0_4 << EOD
50016 11.8608
200152 69.4312
801488 254.639
3200096 982.453
EOD
$r9_0_4 << EOD
50016 60.6539 57.2454 79.4694
200152 82.171 68.3016 101.553
801488 97.6155 92.721 116.487
3200096 100.485 91.2913 123.699
EOD
$r0_0_4 << EOD
50016 15.7954
200152 17.5762
801488 26.427
3200096 22.4785
EOD
$by_0_4 << EOD
50016 114.897
200152 118.157
801488 116.031
3200096 114.189
EOD
$pk_0_4 << EOD
50016 189.912
200152 158.17
801488 152.599
3200096 146.484
EOD
$pc_0_4 << EOD
EOD
$b1_1_0 << EOD
49998 11.9619 11.6058 12.4895
200000 42.9838 31.5314 48.0976
800000 96.5778 71.644 117.386
3200000 219.152 195.249 548.133
EOD
$bn_1_0 << EOD
49998 9.18783
200000 32.5401
800000 66.8406
3200000 180.284
EOD
$r9_1_0 << EOD
49998 98.8572 97.1793 122.377
200000 127.193 122.918 143.531
800000 431.48 421.049 453.452
3200000 1678.15 1506.54 1759.64
EOD
$r0_1_0 << EOD
49998 98.7871
200000 128.059
800000 420.365
3200000 1576.84
EOD
$by_1_0 << EOD
49998 190.896
200000 164.504
800000 78.2235
3200000 55.6808
EOD
$pk_1_0 << EOD
49998 264.53
200000 200.52
800000 94.8992
3200000 67.8579
EOD
$pc_1_0 << EOD
49998 4.45529
200000 6.12535
800000 18.2196
3200000 62.2146
EOD
$b1_1_1 << EOD
49998 25.4482 24.6791 26.2563
200000 108.721 86.0771 112.788
800000 363.993 292.003 441.312
3200000 1447.22 1237.26 1713.34
EOD
$bn_1_1 << EOD
49998 16.9172
200000 66.1692
800000 201.968
3200000 698.71
EOD
$r9_1_1 << EOD
49998 32.8533 32.4543 35.3169
200000 38.9076 38.4921 39.1942
800000 49.0185 47.6558 51.7824
3200000 75.0058 65.6683 77.5164
EOD
$r0_1_1 << EOD
49998 31.1662
200000 38.3657
800000 47.5094
3200000 67.189
EOD
$by_1_1 << EOD
49998 252.885
200000 212.81
800000 134.133
3200000 105.218
EOD
$pk_1_1 << EOD
49998 466.389
200000 430.469
800000 165.309
3200000 123.16
EOD
$pc_1_1 << EOD
49998 4.32444
200000 5.87046
800000 14.0907
3200000 40.0627
EOD
$b1_1_2 << EOD
49998 10.6414 10.1778 11.3314
200000 50.3291 44.6943 51.4956
800000 332.385 322.736 347.559
3200000 1860.06 1652.56 2114.48
EOD
$bn_1_2 << EOD
49998 9.16453
200000 44.1984
800000 286.956
3200000 1469.91
EOD
$r9_1_2 << EOD
49998 14.8816 14.4091 48.6569
200000 21.6308 21.1959 21.8154
800000 33.1543 32.7641 35.9567
3200000 49.9979 45.4882 52.6591
EOD
$r0_1_2 << EOD
49998 14.2571
200000 21.6992
800000 32.4293
3200000 54.063
EOD
$by_1_2 << EOD
49998 63.4803
200000 63.136
800000 62.921
3200000 62.5544
EOD
$pk_1_2 << EOD
49998 173.268
200000 186.696
800000 162.591
3200000 149.175
EOD
$pc_1_2 << EOD
49998 1.70904
200000 1.68405
800000 1.6525
3200000 1.62843
EOD
$b1_1_3 << EOD
49998 9.32727 9.09799 10.2883
200000 39.1806 38.4365 41.0409
800000 255.073 183.116 302.99
3200000 1252.85 1100.52 1419.82
EOD
$bn_1_3 << EOD
49998 9.11266
200000 38.7528
800000 227.853
3200000 1354.18
EOD
$r9_1_3 << EOD
49998 12.0789 11.916 13.4633
200000 14.4313 14.2375 15.1505
800000 20.2888 17.8482 21.9977
3200000 21.7865 20.5705 23.719
EOD
$r0_1_3 << EOD
49998 11.6232
200000 14.3506
800000 18.3846
3200000 22.075
EOD
$by_1_3 << EOD
49998 121.557
200000 114.816
800000 113.536
3200000 112.225
EOD
$pk_1_3 << EOD
49998 193.257
200000 157.573
800000 150.031
3200000 144.997
EOD
$pc_1_3 << EOD
EOD
$b1_1_4 << EOD
49998 9.24009 9.08587 11.8213
200000 38.9041 37.8113 42.8231
800000 185.878 171.2 196.929
3200000 1262.08 1105.83 1482.81
EOD
$bn_1_4 << EOD
49998 9.21872
200000 38.8836
800000 185.546
3200000 1245.67
EOD
$r9_1_4 << EOD
49998 11.4557 10.7046 11.8795
200000 13.3886 12.9285 14.0065
800000 17.4436 16.8753 18.3492
3200000 21.4598 20.151 23.05
EOD
$r0_1_4 << EOD
49998 10.703
200000 13.1479
800000 17.0739
3200000 23.6003
EOD
$by_1_4 << EOD
49998 121.557
200000 118.157
800000 113.536
3200000 112.881
EOD
$pk_1_4 << EOD
49998 193.749
200000 157.389
800000 150.103
3200000 144.993
EOD
$pc_1_4 << EOD
EOD
$lim_0 << EOD
801488 17.1363
3200096 51.1446
EOD
$lim_1 << EOD
200000 6.12535
800000 18.2196
3200000 62.2146
EOD
set termoption noenhanced
set multiplot title 'Scaling over scene size (ours): 320x256, 2 workers; medians, 95 % intervals on solid builds and renders' font ',11'
set logscale xy
set grid
set format x '%.0s%c'
unset key
set origin 0.0000,0.5050
set size 0.2500,0.4350
set title 'spherebox: build: 1 thread, -- 2' font ',9'
set ylabel 'build ms'
set xlabel 'triangles'
plot $b1_0_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $b1_0_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $bn_0_0 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#1f77b4', $b1_0_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $b1_0_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $bn_0_1 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#ff7f0e', $b1_0_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $b1_0_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $bn_0_2 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#2ca02c', $b1_0_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f', $b1_0_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $bn_0_3 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#7f7f7f', $b1_0_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd', $b1_0_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', $bn_0_4 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#9467bd'
set origin 0.2500,0.5050
set size 0.2500,0.4350
set title 'spherebox: render: depth 9, -- 0' font ',9'
set ylabel 'render ms'
set xlabel 'triangles'
plot $r9_0_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $r9_0_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $r0_0_0 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#1f77b4', $r9_0_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $r9_0_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $r0_0_1 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#ff7f0e', $r9_0_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $r9_0_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $r0_0_2 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#2ca02c', $r9_0_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f', $r9_0_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $r0_0_3 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#7f7f7f', $r9_0_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd', $r9_0_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', $r0_0_4 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#9467bd'
set origin 0.5000,0.5050
set size 0.2500,0.4350
set title 'spherebox: bytes/tri, -- cold peak' font ',9'
set ylabel 'bytes per triangle'
set xlabel 'triangles'
plot $by_0_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $pk_0_0 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#1f77b4', $by_0_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $pk_0_1 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#ff7f0e', $by_0_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $pk_0_2 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#2ca02c', $by_0_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f', $pk_0_3 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#7f7f7f', $by_0_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd', $pk_0_4 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#9467bd'
set origin 0.7500,0.5050
set size 0.2500,0.4350
set title 'spherebox: tris/cell, o: limit' font ',9'
set ylabel 'triangles per cell or leaf'
set xlabel 'triangles'
plot $pc_0_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $pc_0_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $pc_0_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $lim_0 using 1:2 with points pt 6 ps 2.5 lw 2 lc rgb '#000000'
set origin 0.0000,0.0700
set size 0.2500,0.4350
set title 'forest: build: 1 thread, -- 2' font ',9'
set ylabel 'build ms'
set xlabel 'triangles'
plot $b1_1_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $b1_1_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $bn_1_0 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#1f77b4', $b1_1_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $b1_1_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $bn_1_1 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#ff7f0e', $b1_1_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $b1_1_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $bn_1_2 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#2ca02c', $b1_1_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f', $b1_1_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $bn_1_3 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#7f7f7f', $b1_1_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd', $b1_1_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', $bn_1_4 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#9467bd'
set origin 0.2500,0.0700
set size 0.2500,0.4350
set title 'forest: render: depth 9, -- 0' font ',9'
set ylabel 'render ms'
set xlabel 'triangles'
plot $r9_1_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $r9_1_0 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#1f77b4', $r0_1_0 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#1f77b4', $r9_1_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $r9_1_1 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#ff7f0e', $r0_1_1 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#ff7f0e', $r9_1_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $r9_1_2 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#2ca02c', $r0_1_2 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#2ca02c', $r9_1_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f', $r9_1_3 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#7f7f7f', $r0_1_3 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#7f7f7f', $r9_1_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd', $r9_1_4 using 1:2:3:4 with yerrorbars pt 7 lc rgb '#9467bd', $r0_1_4 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#9467bd'
set origin 0.5000,0.0700
set size 0.2500,0.4350
set title 'forest: bytes/tri, -- cold peak' font ',9'
set ylabel 'bytes per triangle'
set xlabel 'triangles'
plot $by_1_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $pk_1_0 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#1f77b4', $by_1_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $pk_1_1 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#ff7f0e', $by_1_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $pk_1_2 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#2ca02c', $by_1_3 using 1:2 with linespoints lw 2 pt 7 lc rgb '#7f7f7f', $pk_1_3 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#7f7f7f', $by_1_4 using 1:2 with linespoints lw 2 pt 7 lc rgb '#9467bd', $pk_1_4 using 1:2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '#9467bd'
set origin 0.7500,0.0700
set size 0.2500,0.4350
set title 'forest: tris/cell, o: limit' font ',9'
set ylabel 'triangles per cell or leaf'
set xlabel 'triangles'
plot $pc_1_0 using 1:2 with linespoints lw 2 pt 7 lc rgb '#1f77b4', $pc_1_1 using 1:2 with linespoints lw 2 pt 7 lc rgb '#ff7f0e', $pc_1_2 using 1:2 with linespoints lw 2 pt 7 lc rgb '#2ca02c', $lim_1 using 1:2 with points pt 6 ps 2.5 lw 2 lc rgb '#000000'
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

