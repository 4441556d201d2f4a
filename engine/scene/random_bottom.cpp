#include "scene/random_bottom.hpp"

#include <cmath>
#include <numbers>

#include "scene/insertion.hpp"
#include "scene/packing.hpp"
#include "sim/simulation.hpp"

namespace dem::scene {

namespace {

constexpr double kGridStep = 0.02;  // d_b: clearance grid, so clearances are exact to 0.014 d_b

// The source: grains of diameter d_b poured on a floor at z = 0 and settled.
ParticleStore settled_source(const RandomBottomParams& b, Rng& rng, double* settle_time) {
  ParticleStore src;
  InsertionParams ins;
  ins.container_radius = b.outer_radius;
  ins.z_min = 0.55 * b.diameter;
  ins.diameter = b.diameter;
  const double area = std::numbers::pi * b.outer_radius * b.outer_radius;
  ins.count = static_cast<std::size_t>(std::ceil(b.layers * area / (b.diameter * b.diameter)));
  insert_grains(src, ins, rng, 0);
  SimulationParams sp;
  sp.dt = b.dt;
  sp.contact = b.contact;
  sp.walls.cylinder = walls::CylinderWall{b.outer_radius};
  sp.walls.floor = walls::PlaneWall{0.0};
  Simulation sim(std::move(src), sp);
  SettleParams settle_params;
  settle_params.ke_threshold = b.settle_ke_threshold;
  *settle_time = settle(sim, settle_params).time;
  return sim.collect();
}

}  // namespace

RandomBottomReport add_random_bottom(ParticleStore& p, const RandomBottomParams& b, Rng& rng, std::uint32_t first_id) {
  RandomBottomReport report;
  const ParticleStore src = settled_source(b, rng, &report.settle_time);
  const double d = b.diameter;
  const double r_layer = b.outer_radius - 0.5 * d;  // where centres of the layer can lie
  std::vector<Vec3> floor_layer, lowest;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const Vec3& x = src.x[i];
    if (x.z < d) lowest.push_back(x);
    if (x.z - src.radius[i] < 0.05 * d) floor_layer.push_back(x);  // resting on the floor (overlap ~1e-3 d)
  }
  report.source = layer_roughness(floor_layer, r_layer, kGridStep * d);
  report.source_lowest = layer_roughness(lowest, r_layer, kGridStep * d);

  // Fill: the farthest point from every centre gets a grain, until no point is farther than max_clearance.
  // Each family alone covers its side of the split (the rotating grains the disk r < R_s, the resting
  // ones R_s <= r): both sides are rotation-invariant regions, so the bound holds at every angle the
  // disk turns to, at the split too (covering the layer as laid would not: gaps of the two sides that
  // meet at the seam open holes a grain fits into, seen within 32 tau at R_s = 10 d).
  std::vector<Vec3> layer = floor_layer;
  const double limit = b.max_clearance * d;
  const double rs = b.split_radius;
  for (const bool inner : {true, false}) {
    ClearanceGrid grid(inner ? 0.0 : rs, inner ? std::min(rs - 1e-9, r_layer) : r_layer, kGridStep * d, 3.0 * d);
    for (const Vec3& c : layer)
      if ((std::hypot(c.x, c.y) < rs) == inner) grid.add_centre(c.x, c.y);
    while (grid.largest() > limit) {
      const std::size_t k = grid.largest_at();
      layer.push_back({grid.x(k), grid.y(k), 0.5 * d});
      grid.add_centre(grid.x(k), grid.y(k));
      ++report.filled;
    }
  }
  // Onto the cell's bottom plane: every centre at z_center (the floor layer is flat to its overlaps).
  for (Vec3& c : layer) c.z = b.z_center;
  report.layer = layer_roughness(layer, r_layer, kGridStep * d);
  std::uint32_t id = first_id;
  for (const Vec3& c : layer) {
    const double r = std::hypot(c.x, c.y);
    p.add(c, {}, d, r < b.split_radius ? Family::frozen_rotating : Family::frozen_static, id++);
  }
  return report;
}

}  // namespace dem::scene
