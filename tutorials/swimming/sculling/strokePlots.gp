# The joint loads over the analysed stroke (the second, 1.2-2.4 s), water (sitting: the trunk
# upright, as in ballasted sculling) against land: forces (%BW) and moments (%BW*AL) at the
# wrist, elbow and shoulder, in the inertial frame (x anterior, y up, z right), from
# postProcessing/inverseDynamics/<scenario>/<joint>.dat (columns 29-31: ics.forceNormalised,
# 32-34: ics.momentNormalised). Allrun: gnuplot -e "out='...'" strokePlots.gp
if (!exists("out")) out = "postProcessing/stroke/loads.png"
set terminal pngcairo size 1500,820 font ",11"
set output out
set datafile separator "\t"
set datafile commentschars "#"
set multiplot layout 2,3 title "Sculling: joint loads over the second stroke (water, sitting: lines; land: dashed |F|, |M|)"
set xrange [1.2:2.4]
set grid
set key top left font ",9" opaque
water(j) = sprintf("postProcessing/inverseDynamics/waterSitting/%s.dat", j)
land(j) = sprintf("postProcessing/inverseDynamics/land/%s.dat", j)
do for [j in "wrist elbow shoulder"] {
    set title j." force"
    set ylabel "%BW"
    set xlabel "time [s]"
    plot water(j) u 1:29 w l lw 2 t "x (anterior)", '' u 1:30 w l lw 2 t "y (up)", '' u 1:31 w l lw 2 t "z (right)", \
         land(j) u 1:(sqrt($29**2 + $30**2 + $31**2)) w l dt 2 lc rgb "gray40" t "|F| land"
}
do for [j in "wrist elbow shoulder"] {
    set title j." moment"
    set ylabel "%BW*AL"
    set xlabel "time [s]"
    plot water(j) u 1:32 w l lw 2 t "x (anterior)", '' u 1:33 w l lw 2 t "y (up)", '' u 1:34 w l lw 2 t "z (right)", \
         land(j) u 1:(sqrt($32**2 + $33**2 + $34**2)) w l dt 2 lc rgb "gray40" t "|M| land"
}
unset multiplot
