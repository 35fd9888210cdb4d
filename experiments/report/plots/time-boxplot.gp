# Time to goal per planner in one scenario: a box plot of our successful runs (box from
# the first to the third quartile, the median across it, whiskers to the farthest run
# within 1.5 box lengths, the runs beyond as dots), our mean (+) and the thesis's (open
# circle), on a logarithmic axis so that long tails do not flatten the boxes.
# Variables (gnuplot -e): plots, times and means (written by replan figures), output,
# styles, title, arrivals (how many runs reached the goal: with none, the axes say so).
load plots."/style.gp"
set title title
set ylabel "time to goal [s], log scale"
set logscale y
set ytics (1, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 100, 150, 200, 300)
set mytics 1
# The axis spans the data with a little room, not whole powers of ten.
set autoscale yfix
set offsets 0, 0, graph 0.06, graph 0.06
if (int(arrivals) == 0) {
  set yrange [1:300]
  set label 1 "no run reached the goal" at graph 0.5, 0.5 center
}
set xrange [0.3:blocks + 0.7]
set xtics scale 0
set style fill solid 0.35 border -1
set style boxplot outliers pointtype 7 medianlinewidth 2
set key below horizontal
do for [format in "svg pdf"] {
  eval(format eq "svg" ? svg_terminal : small_pdf_terminal)
  set output output.".".format
  plot for [i=0:blocks-1] times index i using (i + 1):1:(0.6) with boxplot lt style(i) ps 0.5 notitle, \
       means using 1:3:xtic(2) with points pt 1 ps 1.6 lw 2 lc rgb "black" title "ours, mean", \
       means using 1:4 with points pt 6 ps 1.6 lw 2 lc rgb "#c00000" title "thesis, mean"
  unset output
}
