# shear3d view (figures/view/state_view.cpp sets: scene (the 3-D rendering, a PNG), scene_w, scene_h (its
# pixels), title_text, the arrays stop_at and stop_colour (the omega/Omega palette), disk_colour,
# ring_colour, caption).
unset grid
unset border
unset xtics
unset ytics
set lmargin at screen 0.01
set rmargin at screen 0.87
set bmargin at screen 0.08
set tmargin at screen 0.90
set xrange [0:scene_w]
set yrange [0:scene_h]
set size ratio -1
set title title_text font ',20'
palette_spec = ''
do for [k = 1:|stop_at|] { palette_spec = palette_spec . sprintf("%s%g '%s'", k > 1 ? ', ' : '', stop_at[k], stop_colour[k]) }
eval 'set palette defined (' . palette_spec . ')'
set cbrange [0:1]
set cbtics 0.2 out nomirror
unset cblabel
set label 4 'ω/Ω' at screen 0.9075, screen 0.84 center font ',22'
set colorbox user origin screen 0.895, screen 0.2 size screen 0.025, screen 0.6 border
set object 1 rect from screen 0.02, screen 0.025 to screen 0.04, screen 0.055 fc rgb disk_colour fs solid border lc rgb 'black'
set label 1 'frozen: rotating disk (r < R_s)' at screen 0.045, screen 0.04 left font ',14'
set object 2 rect from screen 0.32, screen 0.025 to screen 0.34, screen 0.055 fc rgb ring_colour fs solid border lc rgb 'black'
set label 2 'frozen: static ring (r > R_s)' at screen 0.345, screen 0.04 left font ',14'
set label 3 'half y < 0 cut away: the face is the plane through the axis' at screen 0.87, screen 0.04 right font ',14'
plot scene binary filetype=png with rgbalpha notitle, \
     '+' using (NaN):(NaN):(0.5) with points lc palette notitle
