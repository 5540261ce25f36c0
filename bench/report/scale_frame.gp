# Cost per frame against finite points per frame, affmap and the PCL pipeline (scale_frame.dat).
load dir.'/common.gp'
set title "Cost per frame against points per frame (QVGA, VGA, 1280 x 480, 1280 x 960)"
set logscale xy
set format x "%.0s%c"
set xlabel "finite points in the frame"
set ylabel "median wall time per frame (ms, log scale)"
plot data.'/scale_frame.dat' using 1:2 with linespoints lw 2 pt 7 title "affmap whole frame", \
     data.'/scale_frame.dat' using 1:3 with linespoints lw 2 pt 5 title "PCL tutorial pipeline", \
     data.'/scale_frame.dat' using 1:2:4 with labels offset 0,-1 notitle
