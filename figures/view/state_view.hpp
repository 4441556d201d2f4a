// `shear3d view`: a run's final state as a picture. The grains are lit 3-D spheres (render/grain_scene)
// seen from in front and a little above, with the half y < 0 of the cell removed, so the cut through the
// axis shows the shear band in cross-section. Mobile grains are coloured by omega/Omega: omega = v_theta / r
// = (x v_y - y v_x) / r^2 about the cell axis (x = y = 0), Omega the disk's rotation rate, on a
// perceptually uniform palette (viridis, clamped to [0, 1]); the frozen bottom grains by family (rotating
// disk, static ring) in greys. gnuplot (figures/view/view.gp after plot/style.gp) frames the rendering
// with the title, the colour bar "omega/Omega" and the families' key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/grain_frame.hpp"

namespace dem::view {

struct StateViewInput {
  io::GrainFrame grains;
  double omega_drive = 0.0;  // Omega, sqrt(g/d)
  double split_radius = 0.0, fill_height = 0.0;  // R_s, H (d)
  std::string run_id, source;  // source: the file the grains came from
};

struct StateViewOptions {
  std::filesystem::path out;   // the PNG; the raw rendering (<stem>.scene.png) and the script (<stem>.gp) beside it
  int width = 1600, height = 1000;
};

// The colour of omega/Omega (clamped to [0, 1]) on the palette; also the palette's stops for gnuplot.
struct PaletteStop {
  double at;
  unsigned r, g, b;
};
const std::vector<PaletteStop>& omega_palette();

// Throws std::runtime_error if there are no grains to draw or Omega is not positive.
void draw_state_view(const StateViewInput& in, const StateViewOptions& options);

}  // namespace dem::view
