# Shared settings of the report's plots. Every script is run as
#   gnuplot -e "dir='<bench/report>'; data='<data folder>'; out='<file.png>'" <script>.gp
set terminal pngcairo size 900,540 font "DejaVu Sans,10" noenhanced
set output out
set datafile missing "?"
set grid ytics xtics lc rgb "#dddddd"
set key top left box opaque
