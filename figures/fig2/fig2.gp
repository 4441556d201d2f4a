# Fig. 2: omega(r)/Omega at several heights, one panel per fill height (figures/fig2/fig2.cpp sets:
# n_panels, the arrays csvs, titles and curves (per panel), log_y, R_s_line, r_max,
# slice (the inset picture, '' for none)).
# Panels side by side (placed by hand, not by a layout, so the inset can go where the data leave room).
set multiplot
w = 1.0 / n_panels
set xrange [0:r_max]
set xlabel 'r / R_s'
set ylabel 'ω / Ω'
if (log_y) {
  set logscale y
  set yrange [1e-4 : * < 3]
  set format y '10^{%T}'
  set key bottom left
} else {
  unset logscale y
  set yrange [-0.05:*]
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
  set origin (p - 1) * w, 0.0
  set size w, 0.95
  # column 2 + 4j: the mean of curve j, 3 + 4j its standard error
  plot for [j = 0:n - 1] file using 1:(column(2 + 4 * j)):(column(3 + 4 * j)) with yerrorlines \
       pt series_point[j + 1] ps 0.9 lc rgb series_colour[j + 1] lw 1.5 title columnheader(2 + 4 * j)
}
if (strlen(slice) > 0) {
  set origin 0.09, 0.30
  set size 0.2, 0.28
  set title 'slice at h = H/2, 5% tracers' font ',12'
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
