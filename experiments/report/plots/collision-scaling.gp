# The collision checker's costs against the size of the world (the paper's appendix):
# CPU time per query against the number of static rectangles (city-like maps), per query
# against the number of moving obstacles (grid and the linear scan it replaced, on map 1's
# size and at map 1's density), and per tick (every moving obstacle moved once).
# Variables (gnuplot -e): plots (this folder). Run in DIR/figures by collision-scaling.py.
load plots."/style.gp"
wide_svg_terminal = "set terminal svg size 1200,420 dynamic noenhanced font 'Helvetica,13' background rgb 'white'"
wide_pdf_terminal = "set terminal pdfcairo size 7.2in,2.6in noenhanced font 'Helvetica,8'"
set logscale x
set logscale y
set key top left Left reverse samplen 2
do for [format in "svg pdf"] {
  eval(format eq "svg" ? wide_svg_terminal : wide_pdf_terminal)
  set output "collision-scaling.".format
  set multiplot layout 1,3
  set xlabel "static rectangles"
  set ylabel "CPU time per query [ns]"
  plot for [i=0:1] "data/collision-scaling-static.dat" index i using 1:2 with linespoints lt (i+1) title columnheader(2)
  set xlabel "moving obstacles"
  plot for [i=0:5] "data/collision-scaling-moving.dat" index i using 1:2 with linespoints lt ((i%3)+1) \
       dt 1+(i>=3) title columnheader(2)
  set ylabel "CPU time per tick's update [µs]"
  plot for [i=0:1] "data/collision-scaling-tick.dat" index i using 1:2 with linespoints lt 4 dt 1+i title columnheader(2)
  unset multiplot
  unset output
}
