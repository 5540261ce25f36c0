# Resident memory against the scans in a map, with the straight line between the first and
# the last step as the linear reference (scale_memory.dat).
load dir.'/common.gp'
set title "affmapd resident memory against scans in the map"
set logscale xy
set xlabel "scans in the map"
set ylabel "MB (log scale)"
plot data.'/scale_memory.dat' using 1:2 with linespoints lw 2 pt 7 title "VmRSS", \
     '' using 1:3 with linespoints lw 2 pt 5 title "VmHWM (peak)", \
     '' using 1:4 with lines lw 1 dt 2 lc rgb "black" \
     title "linear growth between the first and last step"
