# path_error: rendered by `gnuplot path_error.gp` in this folder
set terminal pngcairo size 1000,800 noenhanced font "sans,11"
set output "path_error.png"
set title "cdpr4_dr path error (Fig. 10): (-2.5,0,0) -> (2.5,0,5)"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
set datafile separator ","
set key top left
set arrow from 6.42189, graph 0 to 6.42189, graph 1 nohead dashtype 2 lc rgb "red"
plot "path.csv" using 1:(stringcolumn(13) eq "converged" ? $8*1000 : NaN) with lines lw 2 title "feasible", \
     "path.csv" using 1:(stringcolumn(13) ne "converged" ? $8*1000 : NaN) with points pt 7 ps 0.3 lc rgb "gray" title "infeasible (status in path.csv)"
