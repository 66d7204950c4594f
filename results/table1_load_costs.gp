# commit eb52dfb; gcc 12.2.0; flags -std=c11 -O3 -g -march=x86-64-v2 -ffp-contract=off -pthread -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wundef -Wdouble-promotion; simd sse4.1; cpu AMD EPYC (2 cores); 2026-12-13T23:05:48Z
# gnuplot -e "set terminal pngcairo; set output 'x.png'" table1_load_costs.gp
datafile = 'results/table1_load_costs.csv'
set termoption noenhanced
set datafile separator ','
set datafile columnheaders
set title 'Table 1: cost of one 8-byte load from main memory (AMD EPYC, 256 MiB buffer)'
set ylabel 'ns per load (log scale)'
set logscale y
set style fill solid 0.85 border -1
set boxwidth 0.35
set grid ytics
set xrange [-0.6:5.6]
set key below
set xtics rotate by -20 nomirror
plot datafile using ($2-0.18):'modelled_ns':xtic(3) with boxes lc rgb '#1f77b4' title 'modelled: Cell SPE (paper Table 1 cycles at 3.2 GHz)', '' using ($2+0.18):'measured_ns' with boxes lc rgb '#d62728' title 'measured: this CPU through the cellrt runtime (median)', '' using ($2+0.18):'measured_ns_min':(0):(column('measured_ns_max')-column('measured_ns_min')) with vectors nohead lc rgb 'black' title 'measured min-max'

