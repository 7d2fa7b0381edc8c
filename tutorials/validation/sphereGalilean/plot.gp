# Drag coefficient of the fixed and the moving sphere against time, and their difference
# (gnuplot plot.gp after ./Allrun; Allrun passes run=, out= and mesh= of its variant).
if (!exists("run")) run = "run"
if (!exists("out")) out = "cD.png"
if (!exists("mesh")) mesh = run
set terminal pngcairo size 1000,700 font ",11"
set output out
set multiplot layout 2,1 title "Sphere, Re 100: fixed in a uniform stream / moving through still fluid with its mesh (".mesh.")"
set lmargin 12
set grid
set key top right
set ylabel "c_D = 2 F_x / (rho U^2 pi D^2 / 4)"
set yrange [0.9:1.6]
set format x ""
plot 1.09 with lines dt 2 lw 1.5 lc rgb "#000000" title "1.09 (Schiller-Naumann)", \
     run."/fixed/cD.txt" using 1:2 with lines lw 4 lc rgb "#999999" title "fixed sphere, uniform stream", \
     run."/moving/cD.txt" using 1:2 with lines lw 1.5 lc rgb "#c00000" title "moving sphere, still fluid"
set format x "%g"
set xlabel "t U / D"
set ylabel "c_D moving / c_D fixed - 1 (%)"
set autoscale y
set yrange [-0.5:0.5]
unset key
plot "< paste ".run."/fixed/cD.txt ".run."/moving/cD.txt" using 1:(100 * ($4 / $2 - 1)) with lines lw 1.5 lc rgb "#c00000"
unset multiplot
