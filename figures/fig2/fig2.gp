# Fig. 2: omega(r)/Omega at several heights, one panel per fill height (figures/fig2/fig2.cpp sets:
# n_panels, the arrays csvs, titles and curves (per panel), log_y, R_s_line, r_max,
# slice (the inset picture, '' for none)).
set multiplot layout 1, n_panels margins 0.07, 0.98, 0.11, 0.90 spacing 0.07, 0
set xrange [0:r_max]
set xlabel 'r / R_s'
set ylabel 'ω / Ω'
if (log_y) {
  set logscale y
  set yrange [1e-4:2]
  set format y '10^{%T}'
  set key bottom left
} else {
  unset logscale y
  set yrange [-0.05:1.1]
  set format y '%g'
  set key top right
}
if (R_s_line) {
  set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 1.5 lc rgb '#555555'
  set label 1 'R_s' at 1, graph 1.02 center font ',14'
}
do for [p = 1:n_panels] {
  file = csvs[p]
  n = int(curves[p])
  set title titles[p]
  # column 2 + 4j: the mean of curve j, 3 + 4j its standard error
  plot for [j = 0:n - 1] file using 1:(column(2 + 4 * j)):(column(3 + 4 * j)) with yerrorlines \
       pt series_point[j + 1] ps 0.9 lc rgb series_colour[j + 1] lw 1.5 title columnheader(2 + 4 * j)
}
if (strlen(slice) > 0) {
  set origin 0.09, 0.16
  set size 0.2, 0.28
  unset title
  unset xlabel
  unset ylabel
  unset logscale y
  unset key
  unset tics
  unset border
  unset grid
  unset arrow
  unset label 1
  set xrange [0:500]
  set yrange [0:500]
  set size ratio -1
  plot slice binary filetype=png with rgbalpha notitle
}
unset multiplot
