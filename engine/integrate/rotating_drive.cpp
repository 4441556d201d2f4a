#include "integrate/rotating_drive.hpp"

#include <cmath>

namespace dem::integrate {

void RotatingDrive::apply(ParticleStore& p, long step, double dt) const {
  const bool on = running() && step >= start_step;
  const double theta = on ? omega * static_cast<double>(step - start_step) * dt : 0.0;
  const double c = std::cos(theta), s = std::sin(theta);
  const double w = on ? omega : 0.0;
  for (std::size_t i = 0; i < p.n_frozen; ++i) {
    if (p.family[i] != Family::frozen_rotating) continue;
    const Vec3& r0 = p.x_ref[i];
    p.x[i] = {c * r0.x - s * r0.y, s * r0.x + c * r0.y, r0.z};
    p.v[i] = {-w * p.x[i].y, w * p.x[i].x, 0.0};
    p.w[i] = {0.0, 0.0, w};
  }
}

}  // namespace dem::integrate
