# Merging n segments: incremental beside all pairs, measured and extrapolated (merge.dat,
# merge_fit.dat).
load dir.'/common.gp'
set title "Merging n segments into objects, medians of the same run"
set logscale xy
set format x "%.0s%c"
set xlabel "segments merged (n)"
set ylabel "wall time (ms, log scale)"
plot data.'/merge.dat' using 1:2 \
     with linespoints lw 2 pt 7 title "incremental: MultiViewMerger::AddView of every view", \
     data.'/merge.dat' using 1:3 \
     with linespoints lw 2 pt 5 title "all pairs: MergeAllPairs, measured", \
     data.'/merge_fit.dat' using 1:2 \
     with linespoints lw 2 dt 2 pt 4 \
     title "all pairs: O(n^2) extrapolation from the largest measured n"
