# The look shared by replan's figures, loaded by each script. Linetypes 1 to 6 are the
# thesis's planners in the order of its figures' legend (multistage, drrt-noadv, drrt-adv,
# mprrt-noadv, mprrt-adv, rrt-epn), in the colours and markers its figures give them;
# planners it did not compare take 7 and on. Filled markers are ours; the next point type,
# the same marker open, is the thesis's.
set linetype 1 lc rgb "#004586" lw 2 pt 5 ps 1.1
set linetype 2 lc rgb "#ff420e" lw 2 pt 13 ps 1.2
set linetype 3 lc rgb "#d9a400" lw 2 pt 11 ps 1.2
set linetype 4 lc rgb "#579d1c" lw 2 pt 9 ps 1.2
set linetype 5 lc rgb "#7e0021" lw 2 pt 7 ps 1.1
set linetype 6 lc rgb "#3a9be0" lw 2 pt 15 ps 1.2
set linetype 7 lc rgb "#8e44ad" lw 2 pt 5 ps 1.1
set linetype 8 lc rgb "#555555" lw 2 pt 7 ps 1.1
set linetype cycle 8

# Names such as drrt-adv are printed as they are.
set termoption noenhanced
set datafile missing NaN
set grid ytics lc rgb "#cccccc" lw 1 dt 1
set border 3 lw 1
set tics nomirror out

svg_terminal = "set terminal svg size 820,500 dynamic font 'Helvetica,13' background rgb 'white'"
pdf_terminal = "set terminal pdfcairo size 5.6in,3.3in font 'Helvetica,9'"
# For figures set two to a row.
small_pdf_terminal = "set terminal pdfcairo size 3.6in,2.6in font 'Helvetica,8'"
# The linetype of block i (from 0) of a data file, from the `styles` the caller passes.
style(i) = int(word(styles, i + 1))
blocks = words(styles)
