# steady.png (figures/steady/steady_plot.cpp sets: data (steady.csv), t_transient, t_end (tau since the
# disk started), title_text, caption, and for omega_0 (w0_) and the disk torque (tq_): _tested, _mean,
# _slope, _centre (the steady-state check's fitted line), _note) and blocks (steady.blocks.csv: the check's block means).
set datafile separator ','
set key autotitle columnhead opaque font ',11' samplen 1.5
set label 98 title_text at screen 0.5, screen 0.945 center font ',18'
set multiplot layout 3,2 margins 0.08, 0.97, 0.07, 0.89 spacing 0.09, 0.09
set xrange [0:t_end]
shade = "set object 1 rect from 0, graph 0 to t_transient, graph 1 fc rgb '#d9d9d9' fs solid 0.6 noborder behind"
trend(t, tested, mean, slope, centre) = tested && t >= t_transient ? mean + slope * (t - centre) : NaN
set samples 200

# (a) omega_0 and the surface omega at three radii
@shade
set title '(a) surface ω/Ω: ω_0 (r < axis radius) and rings at 0.5, 1, 1.2 R_s' font ',14'
set ylabel 'ω/Ω (clipped to [-0.25, 1.6])'
set yrange [-0.25:1.6]
set key top left horizontal maxrows 2 width -2
set label 1 w0_note at graph 0.02, graph 0.06 left font ',11' front textcolor rgb series_colour[1]
plot data using 1:2 with lines lw 0.5 lc rgb '#b0b0b0' title 'ω_0 (each sample)', \
     '' using 1:3 with lines lw 1 lc rgb series_colour[2] title '0.5 R_s', \
     '' using 1:4 with lines lw 1 lc rgb series_colour[3] title 'R_s', \
     '' using 1:5 with lines lw 1 lc rgb series_colour[4] title '1.2 R_s', \
     trend(x, w0_tested, w0_mean, w0_slope, w0_centre) with lines lw 3 dt 2 lc rgb 'black' title 'ω_0 trend', \
     blocks using 1:2 with points pt 7 ps 1.6 lc rgb 'black' title 'ω_0 block means'
unset label 1
set yrange [*:*]
set key top right vertical maxrows auto width 0
set offsets 0, 0, graph 0.25, 0

# (b) the disk torque
@shade
set title '(b) torque of the grains on the rotating disk' font ',14'
set ylabel 'torque (m g d)'
set label 1 tq_note at graph 0.02, graph 0.06 left font ',11' front textcolor rgb series_colour[1]
plot data using 1:6 with lines lw 1 lc rgb series_colour[1] title 'torque', \
     trend(x, tq_tested, tq_mean, tq_slope, tq_centre) with lines lw 3 dt 2 lc rgb 'black' title 'trend', \
     blocks using 3:4 with points pt 7 ps 1.6 lc rgb 'black' title 'block means'
unset label 1

set offsets 0, 0, 0, 0
# (c) kinetic energy per mobile grain
@shade
set title '(c) kinetic energy per mobile grain' font ',14'
set ylabel 'E (m g d)'
set logscale y
set format y '10^{%L}'
plot data using 1:7 with lines lw 1.5 lc rgb series_colour[1] title 'translational', \
     '' using 1:8 with lines lw 1.5 lc rgb series_colour[2] title 'rotational'
unset logscale y
set format y '%g'

set offsets 0, 0, graph 0.2, 0
# (d) coordination number
@shade
set title '(d) contacts per mobile grain' font ',14'
set ylabel 'Z'
plot data using 1:9 with lines lw 1.5 lc rgb series_colour[1] title 'coordination Z'

set offsets 0, 0, 0, 0
# (e) overlaps
@shade
set title '(e) overlaps of the contacts' font ',14'
set ylabel 'δ/d'
set xlabel 't since the disk started (τ)'
set logscale y
set format y '10^{%L}'
plot data using 1:11 with lines lw 1.5 lc rgb series_colour[1] title 'mean', \
     '' using 1:12 with lines lw 1.5 lc rgb series_colour[2] title 'max'
unset logscale y
set format y '%g'

set offsets 0, 0, graph 0.2, 0
# (f) grain-grain contacts
@shade
set title '(f) contacts with a mobile grain' font ',14'
set ylabel 'contacts'
plot data using 1:10 with lines lw 1.5 lc rgb series_colour[3] title 'contacts'
unset multiplot
