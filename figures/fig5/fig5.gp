# Fig. 5: (a) sigma and the radial width against H, (b) the offset a with the H* fit (figures/fig5/fig5.cpp
# sets: csv, xcol, xerr, x_label, W_scale, W_title, sigma_paper, sigma_line, H_star_paper,
# H_star_paper_err, H_star_band, H_star, H_star_err, lambda, H_star_n). CSV columns: 6 sigma, 10 W,
# 14 a, 18 the erf amplitude (each mean, sem, n, within).
set multiplot
set xrange [0:x_max]    # x_max: 1.2, or above the tallest fill height (fig5.cpp)
set xlabel x_label
set autoscale y
set offsets 0, 0, graph 0.06, 0

# (a) the widths
set origin 0.0, 0.0
set size 0.56, 0.95
set ylabel 'width / R_s'
set yrange [0:*]
set key top left opaque box lc rgb '#bbbbbb' font ',15'
set label 1 '(a)' at graph 0.92, graph 0.94 font ',20'
sigma_points = pooled(csv, 6, series_point[1], 1.4, series_colour[1], 'axial σ (bulk)')
W_points = sprintf("'%s' using (column(xcol)):(column(12) >= 2 ? W_scale * column(10) : NaN):(xerr > 0 ? column(xerr) : 0):(W_scale * column(11)) with xyerrorbars pt 6 ps 1.4 lc rgb '%s' title '%s', '%s' using (column(xcol)):(column(12) == 1 ? W_scale * column(10) : NaN) with points pt 2 ps 1.4 lc rgb '%s' notitle", csv, series_colour[2], W_title, csv, series_colour[2])
if (sigma_line) {
  plot @sigma_points, @W_points, sigma_paper with lines dt 2 lw 2 lc rgb 'black' title sprintf('paper: σ = %g R_s', sigma_paper)
} else {
  plot @sigma_points, @W_points
}

# (b) the offset a (the paper's inset, as a panel of its own)
set origin 0.56, 0.0
set size 0.44, 0.95
set ylabel 'a,  ω_0 / Ω'
set yrange [0:*]
set key top right opaque box lc rgb '#bbbbbb' font ',14' spacing 1.0
set label 1 '(b)' at graph 0.04, graph 0.06 font ',20'
unset object
if (H_star_band) {
  set object 1 rect from H_star_paper - H_star_paper_err, graph 0 to H_star_paper + H_star_paper_err, graph 1 \
      fc rgb '#dddddd' fs solid 0.6 noborder behind
  set label 3 sprintf('paper H* = %g ± %g', H_star_paper, H_star_paper_err) at H_star_paper, graph 0.55 rotate by 90 center font ',12'
}
a_points = pooled(csv, 14, series_point[1], 1.2, series_colour[1], 'a (axial offset)')
omega0_points = pooled(csv, 18, 8, 1.2, series_colour[3], 'ω_0 (surface, Fig. 1)')
if (H_star_n > 0) {
  set arrow 2 from H_star, graph 0 to H_star, graph 1 nohead dt 4 lw 1.5 lc rgb 'black'
  set label 4 sprintf('H* = %.3f ± %.3f', H_star, H_star_err) at H_star, graph 0.5 right offset -0.5, 0 font ',13'
  onset(x) = x < H_star ? 1 : exp(-(x - H_star) / lambda)
  plot @a_points, @omega0_points, onset(x) with lines lw 2 lc rgb 'black' title sprintf('fit min(1, e^{-(H - H*)/λ}), n = %d', H_star_n)
} else {
  plot @a_points, @omega0_points
}
unset multiplot
