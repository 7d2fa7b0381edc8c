# The in-line force of pisoFoamLike and pimpleFoam over cycles 4-6 (gnuplot plot.gp after ./Allrun).
set terminal pngcairo size 1000,500 font ",11"
set output "forces.png"
set title "In-line oscillating cylinder, Re 100, KC 5: in-line force (cycles 4-6)"
set xlabel "t (s)"
set ylabel "F_x (N per m of span, rho = 1)"
set xrange [15:30]
set grid
set key top right
plot "run.openfoam/Fx.txt" using 1:2 with lines lw 3 lc rgb "#999999" title "OpenFOAM pimpleFoam (nOuterCorrectors 1)", \
     "run/Fx.txt" using 1:2 with lines lw 1.5 lc rgb "#c00000" title "AquaID pisoFoamLike"
