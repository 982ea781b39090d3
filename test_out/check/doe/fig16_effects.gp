# fig16_effects: rendered by `gnuplot fig16_effects.gp` in this folder
set terminal pngcairo size 1000,800 noenhanced font "sans,11"
set output "fig16_effects.png"
set title "Effects and interactions (Fig. 16): mean at +1 minus mean at -1"
set style fill solid 0.7 border -1
set boxwidth 0.6
set ylabel "effect on the global index (mm)"
set grid ytics
set xzeroaxis
plot "fig16_effects.dat" using 0:2:xtic(1) with boxes notitle
