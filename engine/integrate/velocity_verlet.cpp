#include "integrate/velocity_verlet.hpp"

#include <cmath>
#include <limits>

namespace dem::integrate {

void kick_drift(ParticleStore& p, double dt) {
  const double half = 0.5 * dt;
  for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) {
    p.v[i] += (half * p.inv_mass[i]) * p.f[i];
    p.w[i] += (half * p.inv_inertia[i]) * p.t[i];
    p.x[i] += dt * p.v[i];
  }
}

SpeedReport kick(ParticleStore& p, double dt) {
  const double half = 0.5 * dt;
  SpeedReport r;
  for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) {
    p.v[i] += (half * p.inv_mass[i]) * p.f[i];
    p.w[i] += (half * p.inv_inertia[i]) * p.t[i];
    const double v2 = norm2(p.v[i]);
    const double w2 = norm2(p.w[i]);
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!(v2 <= r.max_v2) || !(w2 < inf)) {  // true for NaN too, which must not be lost
      r.index = i;
      if (!std::isfinite(v2) || !std::isfinite(w2)) {
        r.max_v2 = inf;
        break;
      }
      r.max_v2 = v2;
    }
  }
  return r;
}

}  // namespace dem::integrate
