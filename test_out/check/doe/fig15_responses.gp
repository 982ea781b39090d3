# fig15_responses: rendered by `gnuplot fig15_responses.gp` in this folder
set terminal pngcairo size 1000,800 noenhanced font "sans,11"
set output "fig15_responses.png"
set title "Global index of the eight tests (Fig. 15, Table 2)"
set style fill solid 0.7 border -1
set boxwidth 0.6
set xlabel "test"
set ylabel "mean ||dp|| in RW_C (mm)"
set xrange [0.3:8.7]
set xtics 1
set grid ytics
plot "fig15_responses.dat" using 1:2 with boxes notitle, "" using 1:2:(sprintf("%.1f", $2)) with labels offset 0,1 notitle
