// A cross-section (r, h) of omega/Omega drawn as filled bands with iso-omega contours between them (Fig. 3
// of Cheng et al. 2006: dark red [0.84, 1], orange [0.24, 0.84], yellow [2.4e-2, 0.24], green
// [2.4e-3, 2.4e-2], blue [2.4e-4, 2.4e-3], white [0, 2.4e-4]).
//
// The binned field is interpolated, not drawn as bins: each bin's value sits at its centre (the outer
// bins' also on the map's edges), the band coordinate t (band k plus the position of log v between the
// band's edges, so t = k exactly on edge k) is interpolated linearly over two triangles per cell of
// centres, and every triangle is cut along t = 1, 2, ... into the bands' polygons. The contours are the
// same cuts, so lines and colours agree. A triangle with a corner in a bin without data, and the map
// above the field's top, are hatched grey: "no data" is never a band's colour.
#pragma once

#include <cstdint>
#include <vector>

#include "render/offscreen_canvas.hpp"

namespace dem::render {

struct BandMap {
  std::vector<double> r_edges, h_edges;  // bin edges (any unit)
  std::vector<double> ratio;             // [h][r] omega/Omega; NaN: no data
  double fill_height = 0.0;              // drawn as a dashed line
  double top = 0.0;                      // the map spans h_edges.front() .. max(top, h_edges.back())
  std::vector<double> levels;            // ascending band edges, e.g. {0, 2.4e-4, ..., 0.84, 1}
  std::vector<Rgba> colours;             // one per band (levels.size() - 1); values above the top: the last
  bool contours = true;                  // draw the iso-omega lines at the band edges
};

// Index of the band holding v (values below levels[0] in band 0, above the top in the last).
int band_of(const BandMap& m, double v);
// The band coordinate of v: band_of(v) + the fraction of log v between its band's edges (linear for the
// lowest band when it starts at 0: the fraction of v / levels[1]); in [0, bands].
double band_coordinate(const BandMap& m, double v);

// Draws the map into a width x height RGBA image (rows top-down) spanning r_edges x [h_edges[0], top].
std::vector<std::uint8_t> draw_band_map(const BandMap& m, int width, int height);

}  // namespace dem::render
