# S.R., success without contact and mean time to goal against a swept key's value, a line
# per planner, three panels side by side (experiments/report/sensitivity_figures.h).
# Variables (gnuplot -e): plots, data, output, styles, xlabel, logx ("1" for a log axis),
# title (the setting).
load plots."/style.gp"
set key outside right center vertical Left reverse samplen 3
if (logx eq "1") { set logscale x; set format x "1e%T" }
set offsets graph 0.03, graph 0.03, 0, 0
do for [format in "svg pdf"] {
  if (format eq "svg") {
    set terminal svg size 1400,420 dynamic font 'Helvetica,13' background rgb 'white'
  } else {
    set terminal pdfcairo size 7.2in,2.4in font 'Helvetica,8'
  }
  set output output.".".format
  set multiplot layout 1,3 title title
  unset key
  set xlabel xlabel
  set yrange [*:101]
  set ylabel "S.R. [%]"
  plot for [i=0:blocks-1] data index i using 1:2 with linespoints lt style(i) title columnheader(2)
  set ylabel "S.R. without contact [%]"
  plot for [i=0:blocks-1] data index i using 1:3 with linespoints lt style(i) title columnheader(2)
  set yrange [0:*]
  set ylabel "time to goal [s]"
  set key outside right center vertical Left reverse samplen 3
  plot for [i=0:blocks-1] data index i using 1:4:5:6 with yerrorlines lt style(i) title columnheader(2)
  unset multiplot
  unset output
}
