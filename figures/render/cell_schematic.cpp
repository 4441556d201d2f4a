#include "render/cell_schematic.hpp"

#include "render/offscreen_canvas.hpp"

namespace dem::render {

std::vector<std::uint8_t> draw_cell_schematic(double h, double r_out, const std::vector<double>& band_r,
                                              const std::vector<double>& band_z, int width, int height) {
  const double margin = 0.08 * r_out, floor = 0.12;
  const double top = (h + floor + margin) * 1.0 + 0.25;
  OffscreenCanvas c(width, height, -r_out - margin, r_out + margin, -floor - margin, top);
  c.clear({255, 255, 255, 255});
  c.fill_rect(-r_out, 0.0, r_out, h, {236, 214, 170, 255});          // the pack
  c.fill_rect(-1.0, -floor, 1.0, 0.0, {178, 24, 43, 255});           // the turning disk, r < R_s
  c.fill_rect(-r_out, -floor, -1.0, 0.0, {120, 120, 120, 255});      // the resting ring
  c.fill_rect(1.0, -floor, r_out, 0.0, {120, 120, 120, 255});
  const Rgba ink{20, 20, 20, 255};
  c.line(-r_out, -floor, -r_out, top - 0.05, ink, 3.0f);              // the cylinder wall
  c.line(r_out, -floor, r_out, top - 0.05, ink, 3.0f);
  c.line(-r_out - margin, h, r_out + margin, h, ink, 1.5f, true);     // the free surface at H
  for (const double side : {-1.0, 1.0})                                // the band, on both sides of the axis
    for (std::size_t i = 1; i < band_r.size(); ++i)
      c.line(side * band_r[i - 1], band_z[i - 1], side * band_r[i], band_z[i], {33, 102, 172, 255}, 3.0f);
  c.line(0.0, -floor, 0.0, top - 0.05, {90, 90, 90, 255}, 1.0f, true);  // the axis
  return c.pixels();
}

}  // namespace dem::render
