# commit 1414a56; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T09:15:53Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" fig6_build_render_tti.gp
datafile = 'fig6_build_render_tti.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set multiplot title 'Fig. 6: 3 scenes x 5 tracers, 1280x1024, depth 9 (medians with 95 % intervals; modelled: 6 SPEs)' font ',12'
set logscale y
set grid ytics
set xrange [-0.5:2.5]
set xtics ('spherebox' 0, 'eye' 1, 'forest' 2)
unset key
set origin 0.0000,0.5050
set size 0.5000,0.4350
set title 'build time (fresh builds)'
set ylabel 'build time (ms, log scale)'
plot datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==0 ? column('build_ms_median') : NaN):'build_ms_lo':'build_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#1f77b4' title 'Uniform Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==1 ? column('build_ms_median') : NaN):'build_ms_lo':'build_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==2 ? column('build_ms_median') : NaN):'build_ms_lo':'build_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#2ca02c' title 'BIH (4x4 packets)', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==3 ? column('build_ms_median') : NaN):'build_ms_lo':'build_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#7f7f7f' title 'Embree (single rays)', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==4 ? column('build_ms_median') : NaN):'build_ms_lo':'build_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#9467bd' title 'Embree (16-wide packets)'
set origin 0.5000,0.5050
set size 0.5000,0.4350
set title 'render time (measured)'
set ylabel 'render time (ms, log scale)'
plot datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==0 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#1f77b4' title 'Uniform Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==1 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==2 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#2ca02c' title 'BIH (4x4 packets)', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==3 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#7f7f7f' title 'Embree (single rays)', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==4 ? column('render_ms_median') : NaN):'render_ms_lo':'render_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#9467bd' title 'Embree (16-wide packets)'
set origin 0.0000,0.0700
set size 0.5000,0.4350
set title 'time to image = build + render, per round'
set ylabel 'time to image (ms, log scale)'
plot datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==0 ? column('tti_ms_median') : NaN):'tti_ms_lo':'tti_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#1f77b4' title 'Uniform Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==1 ? column('tti_ms_median') : NaN):'tti_ms_lo':'tti_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==2 ? column('tti_ms_median') : NaN):'tti_ms_lo':'tti_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#2ca02c' title 'BIH (4x4 packets)', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==3 ? column('tti_ms_median') : NaN):'tti_ms_lo':'tti_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#7f7f7f' title 'Embree (single rays)', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==4 ? column('tti_ms_median') : NaN):'tti_ms_lo':'tti_ms_hi' with yerrorbars pt 7 ps 1.2 lw 1.5 lc rgb '#9467bd' title 'Embree (16-wide packets)'
set origin 0.5000,0.0700
set size 0.5000,0.4350
set title 'modelled Cell render time (cost model)'
set ylabel 'modelled render time (ms, log scale)'
plot datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==0 ? column('modelled_cell_ms') : NaN) with points pt 5 ps 1.4 lc rgb '#1f77b4' title 'Uniform Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==1 ? column('modelled_cell_ms') : NaN) with points pt 5 ps 1.4 lc rgb '#ff7f0e' title 'Hierarchical Grid', datafile using (column('scene_index')+(column('tracer_index')-2)*0.15):(column('tracer_index')==2 ? column('modelled_cell_ms') : NaN) with points pt 5 ps 1.4 lc rgb '#2ca02c' title 'BIH (4x4 packets)'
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
plot '+' using (-1):(-1) with points pt 7 ps 1.5 lc rgb '#1f77b4' title 'Uniform Grid', '+' using (-1):(-1) with points pt 7 ps 1.5 lc rgb '#ff7f0e' title 'Hierarchical Grid', '+' using (-1):(-1) with points pt 7 ps 1.5 lc rgb '#2ca02c' title 'BIH (4x4 packets)', '+' using (-1):(-1) with points pt 7 ps 1.5 lc rgb '#7f7f7f' title 'Embree (single rays)', '+' using (-1):(-1) with points pt 7 ps 1.5 lc rgb '#9467bd' title 'Embree (16-wide packets)'
unset multiplot

