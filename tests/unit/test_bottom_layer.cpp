// The ring bottom admits no grain: wherever a grain of diameter d stands over the layer, some bottom
// grain centre lies within (d + d_b)/2 in the horizontal, so it cannot reach the layer's mid-plane.
// Checked by sampling the plane, at the split too, for many relative rotations of disk and ring.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.hpp"
#include "scene/bottom_layer.hpp"

namespace dem {
namespace {

// Largest distance from any sampled point (r <= r_max) to its nearest bottom centre, with the disk
// grains rotated by `angle`.
double widest_hole(const ParticleStore& p, double angle, double r_max) {
  std::vector<Vec3> c;
  for (std::size_t i = 0; i < p.size(); ++i) {
    Vec3 x = p.x[i];
    if (p.family[i] == Family::frozen_rotating) {
      const double cs = std::cos(angle), sn = std::sin(angle);
      x = {cs * x.x - sn * x.y, sn * x.x + cs * x.y, x.z};
    }
    c.push_back(x);
  }
  double worst = 0.0;
  for (double y = -r_max; y <= r_max; y += 0.05)
    for (double x = -r_max; x <= r_max; x += 0.05) {
      if (x * x + y * y > r_max * r_max) continue;
      double best = 1e9;
      for (const auto& q : c) best = std::min(best, std::hypot(q.x - x, q.y - y));
      worst = std::max(worst, best);
    }
  return worst;
}

TEST(BottomLayer, NoHoleAdmitsAGrainAtAnyDiskAngle) {
  scene::BottomLayerParams b{6.0, 1.3018 * 6.0, 1.0, -0.5};
  Rng rng(1);
  ParticleStore p;
  scene::add_ring_bottom(p, b, rng, 0);
  double worst = 0.0;
  for (double angle : {0.0, 0.01, 0.1, 0.37, 1.0, 2.5})
    worst = std::max(worst, widest_hole(p, angle, b.outer_radius - 1.0));
  std::printf("[measured] widest hole: nearest bottom centre within %.3f d_b (a grain needs 1.0)\n", worst);
  // A grain of diameter d reaches the mid-plane only where the nearest centre is >= (d + d_b)/2;
  // holes of radius < 0.70 keep out every grain with d > 0.4 d_b (the sampling adds <= 0.036).
  EXPECT_LT(worst, 0.70);
}

TEST(BottomLayer, SplitLiesMidwayBetweenRingsAndFamiliesFollowRadius) {
  for (double rs : {6.0, 10.0, 29.2}) {
    scene::BottomLayerParams b{rs, 1.3018 * rs, 1.0, -0.5};
    const double s = scene::ring_spacing(b);
    EXPECT_NEAR(std::fmod(rs / s, 1.0), 0.5, 1e-9);
    EXPECT_LE(s, 0.5 * std::sqrt(3.0) + 1e-12);
    EXPECT_GE(s, 0.75);
    Rng rng(2);
    ParticleStore p;
    scene::add_ring_bottom(p, b, rng, 0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = std::hypot(p.x[i].x, p.x[i].y);
      EXPECT_EQ(p.family[i], r < rs ? Family::frozen_rotating : Family::frozen_static);
      EXPECT_LE(r, b.outer_radius - 0.5 + 1e-9);
    }
    // Away from the wall the layer is at least as dense as a close-packed monolayer (2/sqrt(3) per d_b^2).
    std::size_t inside = 0;
    for (std::size_t i = 0; i < p.size(); ++i) inside += std::hypot(p.x[i].x, p.x[i].y) < rs - 1.0 ? 1 : 0;
    const double area = std::numbers::pi * std::pow(rs - 1.0, 2);
    EXPECT_GE(inside / area, 2.0 / std::sqrt(3.0) - 0.02);
  }
}

}  // namespace
}  // namespace dem
