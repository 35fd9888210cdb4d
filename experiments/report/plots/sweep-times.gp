# Time to goal against the swept count (the thesis's figure 4.6, times.png): our mean over
# the successful runs with its 95 % bootstrap interval, solid, and the thesis's values
# read off its figure, dashed.
# Variables (gnuplot -e): plots (this folder), data (written by replan figures), output
# (file name without extension: .svg and .pdf are written), styles (the linetype of each
# planner block, see style.gp), xlabel.
load plots."/style.gp"
set xlabel xlabel
set ylabel "time to goal [s]"
set yrange [0:*]
set offsets 2, 2, 0, 0
set key outside right center vertical Left reverse samplen 3
do for [format in "svg pdf"] {
  eval(format eq "svg" ? svg_terminal : pdf_terminal)
  set output output.".".format
  plot for [i=0:blocks-1] data index i using 1:2:3:4 with yerrorlines lt style(i) title columnheader(2), \
       for [i=0:blocks-1] data index i using 1:6 with linespoints lt style(i) dt 2 lw 1.5 \
           pt (int(word("4 12 10 8 6 14 4 6", style(i) > 8 ? 8 : style(i)))) notitle, \
       NaN with linespoints lc rgb "black" lw 2 pt 5 title "ours (95 % CI)", \
       NaN with linespoints lc rgb "black" lw 1.5 dt 2 pt 4 title "thesis"
  unset output
}
