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

  // False only if a grain at `x` cannot touch the wall before it has moved `margin` (the force loop
  // evaluates only the grains that may touch until the next list build).
  bool may_touch(const Vec3& x, double r, double margin) const {
    const double inner = radius - r - margin;
    return inner <= 0.0 || x.x * x.x + x.y * x.y > inner * inner;
  }
};

}  // namespace dem::walls
