# The shared style of every shear3d figure, loaded after the figure's variables and before its own
# script (figures/<figure>/<figure>.gp). Set by the figure code: caption (the provenance line).
set encoding utf8
set grid lc rgb '#e0e0e0' lw 1
set border lw 1.2
set tics out nomirror
set key noopaque samplen 2 spacing 1.1
set bars small
set style textbox opaque noborder
# Series k (1-based): colours colour-blind safe (Okabe-Ito, no yellow) and a point type of its own.
array series_colour[7] = ['#0072B2', '#D55E00', '#009E73', '#CC79A7', '#56B4E9', '#E69F00', '#000000']
array series_point[7] = [7, 5, 9, 11, 13, 15, 4]
# The provenance line (cell size against the paper's, preset, realisations, what the error bars are).
set label 99 caption at screen 0.01, screen 0.985 left font ',12' front
# A pooled quantity whose mean, standard error and realisation count are CSV columns c, c+1, c+2,
# against x column xcol (its error column xerr, 0: none): points where n >= 2 with error bars, a cross
# of the same colour where one realisation has it (no spread to show). Use as plot @clause.
pooled(file, c, pt, ps, colour, title) = sprintf("'%s' using (column(xcol)):(column(%d) >= 2 ? column(%d) : NaN):(xerr > 0 ? column(xerr) : 0):%d with xyerrorbars pt %d ps %g lc rgb '%s' title '%s', '%s' using (column(xcol)):(column(%d) == 1 ? column(%d) : NaN) with points pt 2 ps %g lc rgb '%s' notitle", file, c + 2, c, c + 1, pt, ps, colour, title, file, c + 2, c, ps, colour)
