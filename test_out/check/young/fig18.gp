# fig18: rendered by `gnuplot fig18.gp` in this folder
set terminal pngcairo size 1000,800 noenhanced font "sans,11"
set output "fig18.png"
set title "Global index against the Young's modulus (Fig. 18)"
set xlabel "E (GPa)"
set ylabel "mean ||dp|| in RW_C (mm)"
set grid
set arrow from 102.2, graph 0 to 102.2, graph 1 nohead dashtype 2
plot "index_sr.dat" using 1:2 with linespoints lw 2 title "CDPR4_SR*", \
     "index_dr.dat" using 1:2 with linespoints lw 2 title "CDPR4_DR*"
