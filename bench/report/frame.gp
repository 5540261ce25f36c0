# One 640 x 480 frame: affmap's whole frame beside the PCL tutorial pipeline (frame.dat).
load dir.'/common.gp'
set title "One 640 x 480 frame, medians of the same run (label: PCL / affmap)"
set key below
set style data histogram
set style histogram cluster gap 1
set style fill solid 0.8 border -1
set logscale y
set yrange [1:*]
set ylabel "wall time per frame (ms, log scale)"
plot data.'/frame.dat' using 2:xtic(1) title "affmap: bytes to probabilities (1 thread)", \
     '' using 3 title "PCL: NaN removal, normals k = 50 (2 threads), region growing", \
     '' using 0:3:(sprintf("%.0fx", $3 / $2)) with labels offset 0,1 notitle
