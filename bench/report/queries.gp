# Query latency under wrk (bench/server/run.sh): p50 and p99 per load, with the 5 ms target
# (queries.dat).
load dir.'/common.gp'
set title "Query latency under wrk on loopback (target: p99 <= 5 ms at 2,000 requests/s)"
set key below
set style data histogram
set style histogram cluster gap 1
set style fill solid 0.8 border -1
set logscale y
set yrange [0.1:*]
set ylabel "latency (ms, log scale)"
set xtics rotate by -25
set bmargin 6
set arrow from graph 0, first 5 to graph 1, first 5 nohead dt 2 lw 2 lc rgb "red"
set label "5 ms" at graph 0.01, first 6 tc rgb "red"
plot data.'/queries.dat' using 2:xtic(1) title "p50", '' using 3 title "p99"
