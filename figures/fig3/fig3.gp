# Fig. 3: the cross-section maps (figures/fig3/fig3.cpp sets: n_maps, the arrays maps and titles, r_max,
# h_top, dx, dy (map pixel size in R_s), the arrays key_text and key_colour, no_data_text).
# The colour key under the panels: one box per band and the hatch of no data (screen coordinates, so it
# is drawn once in place whichever panel is plotted).
key_x(b) = 0.03 + 0.24 * ((b - 1) % 4)
key_y(b) = 0.055 - 0.035 * int((b - 1) / 4)
do for [b = 1:|key_text|] {
  set object b rect from screen key_x(b), key_y(b) to screen key_x(b) + 0.03, key_y(b) + 0.025 fc rgb key_colour[b] fs solid border lc rgb 'black'
  set label b key_text[b] at screen key_x(b) + 0.04, key_y(b) + 0.0125 left font ',13'
}
b = |key_text| + 1
set object 20 rect from screen key_x(b), key_y(b) to screen key_x(b) + 0.03, key_y(b) + 0.025 fc rgb '#969696' fs pattern 4 border lc rgb 'black'
set label 20 no_data_text at screen key_x(b) + 0.04, key_y(b) + 0.0125 left font ',13'
set multiplot layout 2, 2 margins 0.1, 0.98, 0.16, 0.93 spacing 0.1, 0.12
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
