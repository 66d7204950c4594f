# commit a64456c; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion -Werror; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-20T08:53:21Z
# run in this folder: gnuplot -e "set terminal pngcairo; set output 'x.png'" table1_load_costs.gp
datafile = 'table1_load_costs.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set title 'Table 1: cost of one 8-byte load from main memory (AMD EPYC, 256 MiB buffer)'
set ylabel 'ns per load (log scale)'
set logscale y
set grid ytics
set xrange [-0.6:5.6]
set key top right box opaque
set rmargin 8
set xtics rotate by -20 nomirror
plot datafile using ($2-0.12):'modelled_ns':xtic(3) with points pt 5 ps 1.6 lc rgb '#1f77b4' title 'modelled: Cell SPE (paper Table 1 cycles at 3.2 GHz)', '' using ($2+0.12):'measured_ns_median':'measured_ns_lo':'measured_ns_hi' with yerrorbars pt 7 ps 1.6 lw 1.5 lc rgb '#d62728' title 'measured: this CPU through the cellrt runtime (median, 95 % interval)'

