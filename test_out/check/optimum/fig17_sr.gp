# fig17_sr: rendered by `gnuplot fig17_sr.gp` in this folder
set terminal pngcairo size 1000,800 noenhanced font "sans,11"
set output "fig17_sr.png"
set title "CDPR4_SR global index (mm) over (r_p, h) (Fig. 17): fitted h = 2.203 r_p, paper 3.077 r_p"
set xlabel "r_p (mm)"
set ylabel "h (mm)"
set xrange [0:98]
set yrange [0:150]
set view map
set pm3d map
set contour base
set cntrparam levels auto 15
set palette rgbformulae 33,13,10
set cblabel "mean ||dp|| (mm)"
set object 1 polygon from 35,100 to 98,100 to 98,150 to 35,150 to 35,100 front fs empty border lc rgb "white" lw 2
set label "T1" at 35,100 point pt 7 ps 1 offset 0.5,0.5 front
set label "T2" at 98,100 point pt 7 ps 1 offset 0.5,0.5 front
set label "T3" at 35,150 point pt 7 ps 1 offset 0.5,0.5 front
set label "T4" at 98,150 point pt 7 ps 1 offset 0.5,0.5 front
set label "optimum" at 35.3913,100 point pt 6 ps 2 lc rgb "white" front
splot "map_sr.dat" using 1:2:3 with pm3d notitle, \
      "map_sr.dat" using 1:2:3 with lines nosurface lc rgb "black" notitle, \
      "locus_sr.dat" using 1:2:(0) with points pt 2 lc rgb "white" title "minima", \
      x * 2.20338621 with lines lw 2 lc rgb "white" title "fitted line", \
      x * 3.07692308 with lines dashtype 2 lw 2 lc rgb "gray" title "paper's line"
