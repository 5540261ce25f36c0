# Map insertion of one scan at 0.05 m: affmap beside plain and discretized OctoMap (map.dat).
load dir.'/common.gp'
set title "Inserting one scan at 0.05 m, 5 m range, medians of the same run (label: plain / affmap)"
set key below
set style data histogram
set style histogram cluster gap 1
set style fill solid 0.8 border -1
set logscale y
set yrange [1:*]
set ylabel "wall time per scan (ms, log scale)"
plot data.'/map.dat' using 2:xtic(1) title "affmap OccupancyMap::InsertScan", \
     '' using 3 title "OctoMap insertPointCloud", \
     '' using 4 title "OctoMap insertPointCloud, discretize", \
     '' using 0:3:(sprintf("%.1fx", $3 / $2)) with labels offset 0,1 notitle
