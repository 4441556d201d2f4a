#include "scene/insertion.hpp"

#include <cmath>

#include "core/error.hpp"

namespace dem::scene {

namespace {
struct Lattice {
  double d_max, a, jitter, r_site, lo;
  int n;
};
Lattice lattice_for(const InsertionParams& q) {
  Lattice L;
  L.d_max = q.diameter * (1.0 + q.polydispersity);
  L.a = q.spacing_factor * L.d_max;
  L.jitter = 0.5 * (L.a - L.d_max) * 0.9;
  // Keep a small gap to the wall so no grain starts in contact with it.
  L.r_site = q.container_radius - 0.5 * L.d_max - L.jitter - 0.01 * L.d_max;
  L.n = static_cast<int>(std::floor(L.r_site / L.a));
  L.lo = -L.n * L.a;
  return L;
}
}  // namespace

std::size_t lattice_sites_per_layer(const InsertionParams& q) {
  const Lattice L = lattice_for(q);
  std::size_t count = 0;
  for (int iy = 0; iy <= 2 * L.n; ++iy)
    for (int ix = 0; ix <= 2 * L.n; ++ix) {
      const double x = L.lo + ix * L.a, y = L.lo + iy * L.a;
      if (x * x + y * y <= L.r_site * L.r_site) ++count;
    }
  return count;
}

double insert_grains(ParticleStore& p, const InsertionParams& q, Rng& rng, std::uint32_t first_id) {
  if (q.polydispersity < 0.0 || q.polydispersity >= 1.0) throw InputError("polydispersity must be in [0, 1)");
  const Lattice L = lattice_for(q);
  if (lattice_sites_per_layer(q) == 0) throw InputError("container too narrow to insert grains");
  std::size_t placed = 0;
  double z_top = q.z_min;
  for (int layer = 0; placed < q.count; ++layer) {
    const double z = q.z_min + layer * L.a;
    for (int iy = 0; iy <= 2 * L.n && placed < q.count; ++iy)
      for (int ix = 0; ix <= 2 * L.n && placed < q.count; ++ix) {
        const double x = L.lo + ix * L.a, y = L.lo + iy * L.a;
        if (x * x + y * y > L.r_site * L.r_site) continue;
        const Vec3 pos{x + rng.uniform(-L.jitter, L.jitter), y + rng.uniform(-L.jitter, L.jitter),
                       z + rng.uniform(0.0, L.jitter)};
        const double d = q.diameter * (1.0 + q.polydispersity * rng.uniform(-1.0, 1.0));
        const Vec3 vel{rng.uniform(-q.speed, q.speed), rng.uniform(-q.speed, q.speed), rng.uniform(-q.speed, q.speed)};
        p.add(pos, vel, d, Family::mobile, first_id + static_cast<std::uint32_t>(placed++));
        z_top = std::max(z_top, pos.z);
      }
  }
  return z_top;
}

}  // namespace dem::scene
