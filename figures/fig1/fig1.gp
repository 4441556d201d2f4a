# Fig. 1: (a) omega_0/Omega and (b) R_c/R_s against H (figures/fig1/fig1.cpp sets the variables:
# csv, theory_csv, xcol, xerr, x_label, H_star_line, theory, axis_title, schematic, schematic_title, schematic_subtitle).
set multiplot
set xrange [0:x_max]    # x_max: 1.2, or above the tallest fill height (fig1.cpp)
set autoscale y
set offsets 0, 0, graph 0.06, graph 0.06
set arrow 1 from H_star_line, graph 0 to H_star_line, graph 1 nohead dt 4 lw 1.5 lc rgb 'black'
set label 2 sprintf('H = %g R_s', H_star_line) at H_star_line, graph 1.03 center font ',13'

# Both panels share the x scale (same origin, width and margins); the right column holds the schematic
# (top) and the key of (b) (bottom), where they hide no data.
set lmargin 10
set rmargin 2
# (a): the top row
set origin 0.0, 0.50
set size 0.68, 0.46
set ylabel 'ω_0 / Ω'
set format x ''
unset xlabel
set key bottom left
set label 1 '(a)' at graph 0.02, graph 0.92 font ',20'
omega0 = pooled(csv, 6, series_point[1], 1.4, series_colour[1], axis_title)
amplitude = pooled(csv, 10, 6, 1.4, series_colour[2], 'erf amplitude A')
plot @omega0, @amplitude

# (b): the bottom row; its key in the right column
set origin 0.0, 0.02
set size 0.68, 0.48
set format x '%g'
set xlabel x_label
set ylabel 'R_c / R_s'
set key at screen 0.685, screen 0.40 left top Left reverse font ',14' spacing 1.2
set label 1 '(b)' at graph 0.02, graph 0.92 font ',20'
unset label 2
max_shear = pooled(csv, 18, series_point[1], 1.6, series_colour[1], 'R_c: max. shear rate (as the paper)')
centre = pooled(csv, 14, 6, 1.2, series_colour[2], 'R_c: erf centre')
if (theory) {
  plot @max_shear, @centre, \
       theory_csv using 1:2 with lines dt 3 lw 2 lc rgb 'black' title 'Fenistein et al. 1 - (H/R_s)^{2.5}', \
       '' using 1:3 with lines dt 2 lw 2 lc rgb '#555555' title 'Unger et al. (min. dissipation)'
} else {
  plot @max_shear, @centre
}

# The schematic: top right, beside (a), where there is no data
if (strlen(schematic) > 0) {
  set origin 0.70, 0.58
  set size 0.28, 0.32
  unset arrow
  unset label
  unset xlabel
  unset ylabel
  unset key
  unset tics
  unset border
  unset grid
  set offsets 0, 0, 0, 0
  set xrange [0:600]
  set yrange [0:300]
  set title schematic_title."\n".schematic_subtitle font ',13'
  plot schematic binary filetype=png with rgbalpha notitle
}
unset multiplot
