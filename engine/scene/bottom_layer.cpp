#include "scene/bottom_layer.hpp"

#include <cmath>
#include <numbers>

namespace dem::scene {

double ring_spacing(const BottomLayerParams& b) {
  const double nominal = 0.5 * std::sqrt(3.0) * b.diameter;
  // R_s = (K + 1/2) s_r with K rings inside the split; the ceiling keeps s_r <= sqrt(3)/2 d_b.
  const double k = std::max(0.0, std::ceil(b.split_radius / nominal - 0.5));
  return b.split_radius / (k + 0.5);
}

std::size_t add_ring_bottom(ParticleStore& p, const BottomLayerParams& b, Rng& rng, std::uint32_t first_id) {
  const double s_r = ring_spacing(b);
  const double r_max = b.outer_radius - 0.5 * b.diameter;
  std::size_t added = 0;
  auto put = [&](double r, double phi) {
    const Vec3 x{r * std::cos(phi), r * std::sin(phi), b.z_center};
    const Family fam = r < b.split_radius ? Family::frozen_rotating : Family::frozen_static;
    p.add(x, {}, b.diameter, fam, first_id + static_cast<std::uint32_t>(added++));
  };
  put(0.0, 0.0);  // the grain on the axis
  for (int k = 1;; ++k) {
    const double r = k * s_r;
    if (r > r_max) break;
    const int n = static_cast<int>(std::floor(2.0 * std::numbers::pi * r / b.diameter));
    const double phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    for (int m = 0; m < n; ++m) put(r, phase + 2.0 * std::numbers::pi * m / n);
  }
  return added;
}

}  // namespace dem::scene
