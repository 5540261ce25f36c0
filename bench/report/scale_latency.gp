# Paced query latency against the scans in a map (scale_latency.dat).
load dir.'/common.gp'
set title "Query latency paced to about 2,000 requests/s against scans in the map"
set logscale xy
set xlabel "scans in the map"
set ylabel "latency (ms, log scale)"
set arrow from graph 0, first 5 to graph 1, first 5 nohead dt 2 lw 2 lc rgb "red"
set label "5 ms" at graph 0.01, first 6 tc rgb "red"
plot data.'/scale_latency.dat' using 1:2 with linespoints lw 2 pt 7 title "candidates p50", \
     '' using 1:3 with linespoints lw 2 pt 7 dt 2 title "candidates p99", \
     '' using 1:4 with linespoints lw 2 pt 5 title "segments p50", \
     '' using 1:5 with linespoints lw 2 pt 5 dt 2 title "segments p99"
