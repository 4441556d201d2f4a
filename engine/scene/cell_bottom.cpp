#include "scene/cell_bottom.hpp"

#include <stdexcept>

#include "scene/bottom_layer.hpp"

namespace dem::scene {

std::size_t add_cell_bottom(ParticleStore& p, const CellConfig& c, Rng& rng, RandomBottomReport* report) {
  const double z_center = -0.5 * c.bottom_diameter;
  if (c.bottom == "rings")
    return add_ring_bottom(p, {c.split_radius, c.outer_radius, c.bottom_diameter, z_center}, rng, 0);
  if (c.bottom == "random") {
    RandomBottomParams b;
    b.split_radius = c.split_radius;
    b.outer_radius = c.outer_radius;
    b.diameter = c.bottom_diameter;
    b.z_center = z_center;
    b.contact = c.contact;
    b.dt = c.dt;
    b.settle_ke_threshold = c.settle_ke_threshold;
    const std::size_t before = p.size();
    const RandomBottomReport r = add_random_bottom(p, b, rng, 0);
    if (report) *report = r;
    return p.size() - before;
  }
  throw std::invalid_argument("unknown bottom '" + c.bottom + "' (rings or random)");
}

}  // namespace dem::scene
