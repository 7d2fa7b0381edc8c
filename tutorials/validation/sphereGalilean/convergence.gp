# The drag against the mesh: cD of the fixed sphere on the three O-grids (results.coarse.tsv,
# results.tsv, results.fine.tsv) and the two tetrahedral meshes (results.tet.coarse.tsv,
# results.tet.tsv) against h = cells^(-1/3), an index of resolution (the two kinds of mesh fill
# different domains, so their h are not the same cell size), with 1.09 and its 5 % band and the
# O-grids' extrapolation to h = 0 (cD = c + k N^-p through the three: README.md); the parts
# (pressure, viscous) below.   gnuplot convergence.gp -> convergence.png
set terminal pngcairo size 1000,700 font ",11"
set output "convergence.png"
quantity(file, key) = real(system("awk -F '\t' '$1 == \"" . key . "\" { print $2 }' " . file))
h(file) = quantity(file, "cells") ** (-1.0 / 3)
og = "results.coarse.tsv results.tsv results.fine.tsv"
tet = "results.tet.coarse.tsv results.tet.tsv"
set print $O
do for [f in og] { print sprintf("%g %g %g %g %g", h(f), quantity(f, "cD_fixed_mean_last_5s"), quantity(f, "cD_moving_mean_last_5s"), quantity(f, "cD_pressure_fixed"), quantity(f, "cD_viscous_fixed")) }
set print $T
do for [f in tet] { print sprintf("%g %g %g %g %g", h(f), quantity(f, "cD_fixed_mean_last_5s"), quantity(f, "cD_moving_mean_last_5s"), quantity(f, "cD_pressure_fixed"), quantity(f, "cD_viscous_fixed")) }
unset print
# Richardson through the three O-grids, cD = c + k N^-p (N = 12, 16, 24): p by bisection
f12 = quantity("results.coarse.tsv", "cD_fixed_mean_last_5s")
f16 = quantity("results.tsv", "cD_fixed_mean_last_5s")
f24 = quantity("results.fine.tsv", "cD_fixed_mean_last_5s")
g(p) = (12.0**-p - 16.0**-p) / (16.0**-p - 24.0**-p) - (f12 - f16) / (f16 - f24)
lo = 0.5; hi = 6.0
do for [i = 1:60] { mid = (lo + hi) / 2; if (g(lo) * g(mid) <= 0) { hi = mid } else { lo = mid } }
p = (lo + hi) / 2
c = f24 - (f16 - f24) / (16.0**-p - 24.0**-p) * 24.0**-p
set print $X
print sprintf("0 %g", c)
unset print
set multiplot layout 2,1 title "Sphere, Re 100: steady drag against the mesh (fixed sphere; moving sphere the same to 0.01 %)"
set lmargin 12
set grid
set key bottom right height 1
set xrange [0:0.04]
set format x ""
set ylabel "c_D"
set yrange [1.0:1.2]
set label 1 "1.09 +- 5 % (the target)" at graph 0.01, first 1.09 * 1.05 - 0.007 textcolor rgb "#507050" front
plot 1.09 * 1.05 with filledcurves y=1.09 * 0.95 fc rgb "#e8f0e8" notitle, \
     1.09 with lines dt 2 lw 1.5 lc rgb "#000000" title "1.09 (Schiller-Naumann)", \
     1.087 with lines dt 3 lw 1.5 lc rgb "#555555" title "1.087 (Johnson and Patel 1999)", \
     $O using 1:2 with linespoints pt 7 ps 1.5 lw 2 lc rgb "#0050a0" title "hexahedral O-grid, N = 12, 16, 24", \
     $T using 1:2 with linespoints pt 5 ps 1.5 lw 2 lc rgb "#c00000" title "scanToMesh tetrahedra (no prism layers)", \
     $X using 1:2 with points pt 9 ps 2 lc rgb "#0050a0" title sprintf("O-grids extrapolated: %.4f (order %.2f)", c, p)
unset label 1
set format x "%g"
set xlabel "h = cells^{-1/3} (an index of resolution)"
set ylabel "part of c_D"
set yrange [0.45:0.7]
set key top left maxrows 2
plot $O using 1:4 with linespoints pt 7 ps 1.2 lw 2 lc rgb "#0050a0" title "O-grid: pressure", \
     $O using 1:5 with linespoints pt 6 ps 1.2 lw 2 dt 2 lc rgb "#0050a0" title "O-grid: viscous", \
     $T using 1:4 with linespoints pt 5 ps 1.2 lw 2 lc rgb "#c00000" title "tetrahedra: pressure", \
     $T using 1:5 with linespoints pt 4 ps 1.2 lw 2 dt 2 lc rgb "#c00000" title "tetrahedra: viscous"
unset multiplot
