# Success rate against the swept count (the thesis's figure 4.7, success-rate.png): ours
# solid, the thesis's read off its figure dashed. Planners are set a little apart along x
# so that the many lines at 100 % stay visible.
# Variables (gnuplot -e): plots, data, output, styles, xlabel (see sweep-times.gp).
load plots."/style.gp"
set xlabel xlabel
set ylabel "success rate [%]"
set yrange [*:101]
set offsets 2, 2, 0, 0
set key outside right center vertical Left reverse samplen 3
shift(i) = (i - (blocks - 1) / 2.0) * 0.35
do for [format in "svg pdf"] {
  eval(format eq "svg" ? svg_terminal : pdf_terminal)
  set output output.".".format
  plot for [i=0:blocks-1] data index i using ($1 + shift(i)):5 with linespoints lt style(i) title columnheader(2), \
       for [i=0:blocks-1] data index i using ($1 + shift(i)):7 with linespoints lt style(i) dt 2 lw 1.5 \
           pt (int(word("4 12 10 8 6 14 4 6", style(i) > 8 ? 8 : style(i)))) notitle, \
       NaN with linespoints lc rgb "black" lw 2 pt 5 title "ours", \
       NaN with linespoints lc rgb "black" lw 1.5 dt 2 pt 4 title "thesis"
  unset output
}
