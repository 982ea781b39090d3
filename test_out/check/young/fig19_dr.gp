# fig19_dr: rendered by `gnuplot fig19_dr.gp` in this folder
set terminal pngcairo size 1000,800 noenhanced font "sans,11"
set output "fig19_dr.png"
set title "CDPR4_DR* error along (-2.32,0,0)->(2.32,0,3.75) for three E (Fig. 19)"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
set arrow from 1.34958, graph 0 to 1.34958, graph 1 nohead dashtype 2
plot "path_dr.dat" using 1:2 with lines lw 2 title "E_min = 67.2 GPa", \
     "" using 1:3 with lines lw 2 title "E_mean = 102.2 GPa", \
     "" using 1:4 with lines lw 2 title "E_max = 137.2 GPa"
