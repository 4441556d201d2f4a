// A horizontal slice through the pack drawn like the MRI image of Fig. 2a (inset): grains cut by the
// plane z = height as discs of their cut radius, a few percent of them "tracers" drawn bright on the
// dark bulk, and the cylinder wall as a bright ring (the paper's seeds glued to the wall).
#pragma once

#include <cstdint>
#include <vector>

#include "render/offscreen_canvas.hpp"

namespace dem::render {

struct SliceGrain {
  double x, y, z, radius;
  bool tracer;
};

// width x width RGBA image (rows top-down) of the square [-outer_radius, outer_radius]^2.
std::vector<std::uint8_t> draw_slice(const std::vector<SliceGrain>& grains, double height, double outer_radius, int width);

}  // namespace dem::render
