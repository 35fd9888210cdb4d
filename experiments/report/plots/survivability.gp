# The share of places where a robot standing still is still untouched by any moving
# obstacle, against time: one curve per scenario (replan survivability).
# Variables (gnuplot -e): plots, data, output, horizon, styles (a linetype per scenario).
load plots."/style.gp"
set xlabel "time standing still [s]"
set ylabel "places untouched [%]"
set xrange [0:horizon + 0]
set yrange [0:101]
set key outside right center vertical Left reverse samplen 3
do for [format in "svg pdf"] {
  eval(format eq "svg" ? svg_terminal : pdf_terminal)
  set output output.".".format
  plot for [i=0:blocks-1] data index i using 1:(100 * $2) with steps lt style(i) lw 2 title columnheader(1)
  unset output
}
