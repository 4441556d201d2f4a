#include "render/slice_view.hpp"

#include <cmath>

namespace dem::render {

std::vector<std::uint8_t> draw_slice(const std::vector<SliceGrain>& grains, double height, double outer_radius, int width) {
  const double half = 1.04 * outer_radius;
  OffscreenCanvas canvas(width, width, -half, half, -half, half);
  canvas.clear({0, 0, 0, 255});
  canvas.fill_disc(0.0, 0.0, outer_radius, {28, 28, 34, 255}, 180);
  for (const auto& g : grains) {
    const double dz = g.z - height;
    if (std::fabs(dz) >= g.radius) continue;
    const double cut = std::sqrt(g.radius * g.radius - dz * dz);
    canvas.fill_disc(g.x, g.y, cut, g.tracer ? Rgba{250, 250, 235, 255} : Rgba{70, 70, 80, 255});
  }
  canvas.circle(0.0, 0.0, outer_radius, {250, 250, 235, 255}, 4.0f);
  return canvas.pixels();
}

}  // namespace dem::render
