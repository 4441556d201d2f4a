#include "scene/packing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.hpp"

namespace dem::scene {

SettleReport settle(Simulation& sim, const SettleParams& q, Observer* progress) {
  const double dt = sim.params().dt;
  const long chunk = std::max(1L, static_cast<long>(std::lround(q.check_interval / dt)));
  const long t0 = sim.step();
  const long max_steps = static_cast<long>(std::lround(q.max_time / dt));
  const long min_steps = static_cast<long>(std::lround(q.min_time / dt));
  SettleReport r;
  for (;;) {
    sim.run(chunk);
    if (progress) progress->observe(sim);
    const long done = sim.step() - t0;
    r.time = static_cast<double>(done) * dt;
    r.ke_per_grain = sim.kinetic_energy_per_mobile();
    if (done >= min_steps && r.ke_per_grain < q.ke_threshold) return r;
    if (done >= max_steps) {
      std::ostringstream os;
      os << "pack did not settle within " << q.max_time << " tau: kinetic energy per grain is " << r.ke_per_grain
         << " m g d, above the threshold " << q.ke_threshold << " (raise protocol.settle_max_time or the threshold)";
      throw InputError(os.str());
    }
  }
}

ParticleStore trim_to_height(const ParticleStore& p, double height) {
  std::vector<bool> keep(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) keep[i] = is_frozen(p.family[i]) || p.x[i].z <= height;
  ParticleStore out = p;
  out.remove_if_not(keep);
  return out;
}

PackingStats packing_stats(const ParticleStore& p, double container_radius, double z_bottom) {
  PackingStats s;
  s.frozen = p.n_frozen;
  s.mobile = p.n_mobile();
  double v_total = 0.0;
  s.top_centre = z_bottom;
  for (std::size_t i = p.n_frozen; i < p.size(); ++i) {
    const double r = p.radius[i];
    v_total += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    s.top_centre = std::max(s.top_centre, p.x[i].z);
  }
  const double top = s.top_centre - z_bottom;
  const double lo = z_bottom + 0.2 * top, hi = z_bottom + 0.8 * top;
  double v_slab = 0.0;
  for (std::size_t i = p.n_frozen; i < p.size(); ++i)
    if (p.x[i].z >= lo && p.x[i].z < hi) v_slab += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
  const double area = std::numbers::pi * container_radius * container_radius;
  if (hi > lo) s.bulk_fraction = v_slab / (area * (hi - lo));
  if (s.bulk_fraction > 0.0) s.surface_height = v_total / (s.bulk_fraction * area);
  return s;
}

}  // namespace dem::scene
