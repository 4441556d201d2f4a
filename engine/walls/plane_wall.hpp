// A static horizontal plane z = z0 with grains above it (a flat floor).
#pragma once

#include "core/vec3.hpp"

namespace dem::walls {

struct PlaneWall {
  double z0;

  bool touches(const Vec3& x, double r, Vec3& n, double& overlap) const {
    const double gap = x.z - z0;
    if (gap >= r) return false;
    overlap = r - gap;
    n = {0.0, 0.0, 1.0};
    return true;
  }

  // False only if a grain at `x` cannot touch the plane before it has moved `margin`.
  bool may_touch(const Vec3& x, double r, double margin) const { return x.z - z0 < r + margin; }
};

}  // namespace dem::walls
