// The cell's outer wall: a static cylinder about the z axis, grains inside. Against a wall the contact
// law is used with an infinitely large, infinitely heavy partner (m_eff = m_i, d = d_i).
#pragma once

#include <cmath>

#include "core/vec3.hpp"

namespace dem::walls {

struct CylinderWall {
  double radius;

  // True if a grain of radius `r` at `x` touches the wall; fills the normal (wall to grain, inward)
  // and the overlap.
  bool touches(const Vec3& x, double r, Vec3& n, double& overlap) const {
    const double rho2 = x.x * x.x + x.y * x.y;
    const double inner = radius - r;
    if (rho2 <= inner * inner || inner <= 0.0) return false;
    const double rho = std::sqrt(rho2);
    overlap = rho + r - radius;
    n = {-x.x / rho, -x.y / rho, 0.0};
    return true;
  }
};

}  // namespace dem::walls
