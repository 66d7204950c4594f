# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:48:20Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" fig5_rays_per_depth.gp
datafile = 'fig5_rays_per_depth.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot layout 1,2 title 'Fig. 5: rays per recursion depth (depth limit 8)'
set title 'share of all rays traced'
set xlabel 'recursion depth (0 = primary rays)'
set ylabel 'share of all rays (%)'
set style data histogram
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set key top right
set grid ytics
set yrange [0:100]
plot datafile using (100*column('spherebox_share')):xtic(1) title 'spherebox' lc rgb '#d62728', datafile using (100*column('eye_share')) title 'eye' lc rgb '#17becf', datafile using (100*column('forest_share')) title 'forest' lc rgb '#8c564b'
set title 'coherence: active lanes of BIH (4x4 packets)'
set style data linespoints
set ylabel 'active lanes per packet (%)'
set xrange [-0.3:8.3]
set xtics 1
plot datafile using 'depth':(100*column('spherebox_bih_lanes')) title 'spherebox' lw 2 pt 5 lc rgb '#d62728', datafile using 'depth':(100*column('eye_bih_lanes')) title 'eye' lw 2 pt 7 lc rgb '#17becf', datafile using 'depth':(100*column('forest_bih_lanes')) title 'forest' lw 2 pt 9 lc rgb '#8c564b'
unset multiplot

