# Fig. 3: the cross-section maps (figures/fig3/fig3.cpp sets: n_maps, the arrays maps and titles, r_max,
# h_top, dx, dy (map pixel size in R_s), the arrays key_text and key_colour, no_data_text).
set multiplot layout 2, 2 margins 0.07, 0.98, 0.17, 0.93 spacing 0.08, 0.12
set xrange [0:r_max]
set yrange [0:h_top]
set size ratio -1
set xlabel 'r / R_s'
set ylabel 'h / R_s'
set tics out
unset grid
do for [p = 1:n_maps] {
  set title titles[p]
  plot maps[p] binary filetype=png dx=dx dy=dy origin=(0,0) with rgbalpha notitle
}
unset multiplot
# The colour key: one box per band, and the hatch of no data.
set multiplot
unset border
unset tics
unset xlabel
unset ylabel
unset title
set size ratio 0
set origin 0, 0
set size 1, 1
set xrange [0:1]
set yrange [0:1]
do for [b = 1:|key_text|] {
  x0 = 0.02 + 0.13 * (b - 1)
  set object b rect from screen x0, 0.02 to screen x0 + 0.03, 0.06 fc rgb key_colour[b] fs solid border lc rgb 'black'
  set label b key_text[b] at screen x0, 0.09 left font ',12'
}
x0 = 0.02 + 0.13 * |key_text|
set object 20 rect from screen x0, 0.02 to screen x0 + 0.03, 0.06 fc rgb '#969696' fs pattern 4 border lc rgb 'black'
set label 20 no_data_text at screen x0, 0.09 left font ',12'
plot NaN notitle
unset multiplot
