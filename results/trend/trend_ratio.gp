# commit faadfe1-dirty; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T04:03:05Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" trend_ratio.gp
datafile = 'trend.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot layout 1,3 title "render time / Embree single rays held to sse4.2, AMD EPYC\nbars: interval of the median over rounds (95 % from 6 rounds, min-max with fewer); commits against another Embree left out" font ',10'
set xtics rotate by -45 font ',8' ('130e483' 0, 'a4dba34' 1, '60494ac' 2, 'cfd2201' 3, 'a48802d' 4, 'eb52dfb' 5, '2d285eb' 6, '6a9b29e' 7)
set xrange [-0.5:7.5]
set grid ytics
set key below font ',9'
set title 'spherebox'
set ylabel 'ratio'
plot datafile using (strcol('series') eq 'spherebox grid' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#1f77b4' title 'Uniform Grid', datafile using (strcol('series') eq 'spherebox hgrid' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (strcol('series') eq 'spherebox bih' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#2ca02c' title 'BIH (4x4 packets)'
set title 'eye'
set ylabel 'ratio'
plot datafile using (strcol('series') eq 'eye grid' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#1f77b4' title 'Uniform Grid', datafile using (strcol('series') eq 'eye hgrid' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (strcol('series') eq 'eye bih' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#2ca02c' title 'BIH (4x4 packets)'
set title 'forest'
set ylabel 'ratio'
plot datafile using (strcol('series') eq 'forest grid' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#1f77b4' title 'Uniform Grid', datafile using (strcol('series') eq 'forest hgrid' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (strcol('series') eq 'forest bih' ? column('commit_index') : NaN):'ratio_median':'ratio_lo':'ratio_hi' with yerrorlines lc rgb '#2ca02c' title 'BIH (4x4 packets)'
unset multiplot

