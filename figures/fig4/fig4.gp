# Fig. 4: (a) omega(h)/Omega on the axis with the gaussian fits, (b) the collapse (figures/fig4/fig4.cpp
# sets: csv, axis_radius (d), n_runs, the arrays a_mean, sigma_mean and titles, fits, collapse, collapse_x_max).
if (collapse) {
  set multiplot layout 1, 2 margins 0.1, 0.98, 0.11, 0.90 spacing 0.1, 0
} else {
  set multiplot layout 1, 1 margins 0.1, 0.98, 0.11, 0.90
}
set xlabel 'h / R_s'
set ylabel 'ω / Ω'
set autoscale
set offsets graph 0.02, graph 0.02, graph 0.05, graph 0.05
set key bottom left
set title sprintf('(a) ω(h) on the axis, r < %g d', axis_radius)
gauss(x, a, s) = a + (1 - a) * exp(-x**2 / (2 * s**2))
if (fits) {
  plot for [k = 0:n_runs - 1] csv using ($1 == k ? $3 : NaN):4:5 with yerrorbars pt series_point[k + 1] ps 1.1 \
         lc rgb series_colour[k + 1] title titles[k + 1], \
       for [k = 0:n_runs - 1] gauss(x, a_mean[k + 1], sigma_mean[k + 1]) with lines dt 2 lw 1.5 lc rgb series_colour[k + 1] notitle
} else {
  plot for [k = 0:n_runs - 1] csv using ($1 == k ? $3 : NaN):4:5 with yerrorbars pt series_point[k + 1] ps 1.1 \
         lc rgb series_colour[k + 1] title titles[k + 1]
}
if (collapse) {
  set title '(b) collapse onto a gaussian'
  set xlabel 'h / σ'
  set ylabel '(ω/Ω - a) / (1 - a)'
  set xrange [0:collapse_x_max]
  set yrange [-1 < * : * < 2]
  set key bottom left
  plot for [k = 0:n_runs - 1] csv using ($1 == k ? $12 : NaN):13:14 with yerrorbars pt series_point[k + 1] ps 1.1 \
         lc rgb series_colour[k + 1] title titles[k + 1], \
       exp(-x**2 / 2) with lines lw 2.5 lc rgb 'black' title 'exp(-x^2/2)'
}
unset multiplot
