// The height profiles against closed forms: exact slices of spheres, the free surface of a step
// profile, the centre density of grains at known heights.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measure/height_profile.hpp"

namespace dem::measure {
namespace {

TEST(HeightProfile, SlicesOfAGrainAddUpToItsVolumeAndFollowTheCapFormula) {
  ParticleStore p;
  p.add({0.3, -0.2, 1.013}, {}, 1.0, Family::mobile, 0);
  HeightProfile prof(HeightProfileGrid{2.0, 3.0});
  prof.add_sample(p);
  prof.add_sample(p);  // two identical samples: the same mean
  const auto r = prof.result();
  const double area = std::numbers::pi * 4.0;
  double total = 0.0;
  for (double phi : r.phi) total += phi * area * 0.05;
  EXPECT_NEAR(total, std::numbers::pi / 6.0, 1e-12);
  // The slice [1.0, 1.05]: pi (R^2 u - u^3/3) between u = -0.013 and 0.037 (R = 0.5).
  const auto cap = [](double u) { return std::numbers::pi * (0.25 * u - u * u * u / 3.0); };
  EXPECT_NEAR(r.phi[20] * area * 0.05, cap(0.037) - cap(-0.013), 1e-13);
  EXPECT_EQ(r.phi[9], 0.0);  // below the grain (0.45 .. 0.5 ends at its bottom 0.513)
}

TEST(HeightProfile, FreeSurfaceOfAStepProfileIsTheStep) {
  std::vector<double> edges, phi;
  for (int k = 0; k <= 100; ++k) edges.push_back(0.05 * k);
  for (int k = 0; k < 100; ++k) phi.push_back(k < 60 ? 0.6 : 0.0);  // phi = 0.6 up to h = 3
  double bulk = 0.0;
  EXPECT_NEAR(free_surface_height(edges, phi, &bulk), 3.0, 1e-12);  // half-way between the slice centres 2.975, 3.025
  EXPECT_NEAR(bulk, 0.6, 1e-12);
  // A linear fall from 0.6 at h = 2 to 0 at h = 4 crosses half its bulk (0.3) at h = 3.
  for (int k = 0; k < 100; ++k) {
    const double c = 0.05 * k + 0.025;
    phi[static_cast<std::size_t>(k)] = c < 2.0 ? 0.6 : std::max(0.0, 0.6 * (4.0 - c) / 2.0);
  }
  // The bulk is the mean over the middle half of [0, 4]: 1 .. 3, where phi is 0.6 then falls: 0.525.
  const double h = free_surface_height(edges, phi, &bulk);
  EXPECT_NEAR(bulk, 0.525, 1e-3);
  EXPECT_NEAR(h, 4.0 - 2.0 * (0.5 * bulk) / 0.6, 1e-9);
  EXPECT_TRUE(std::isnan(free_surface_height(edges, std::vector<double>(100, 0.0))));
}

TEST(HeightProfile, CentreDensityCountsGrainsAtTheirHeightsAwayFromTheWall) {
  ParticleStore p;
  p.add({0.0, 0.0, 0.55}, {}, 1.0, Family::mobile, 0);
  p.add({1.0, 0.0, 0.57}, {}, 1.0, Family::mobile, 1);
  p.add({0.0, 2.7, 0.56}, {}, 1.0, Family::mobile, 2);   // within 1 d of the wall (r_max = 3): not counted
  p.add({0.0, -1.0, -0.45}, {}, 1.0, Family::mobile, 3); // sunk below h = 0
  HeightProfile prof(HeightProfileGrid{3.0, 2.0});
  prof.add_sample(p);
  const auto r = prof.result();
  const double slab = std::numbers::pi * 4.0 * 0.1;  // r < 2, 0.1 d thick
  // Bins of 0.1 d from h = -1: 0.55 and 0.57 fall in [0.5, 0.6) (bin 15), -0.45 in [-0.5, -0.4) (bin 5).
  EXPECT_NEAR(r.density[15], 2.0 / slab, 1e-12);
  EXPECT_NEAR(r.density[5], 1.0 / slab, 1e-12);
  double others = 0.0;
  for (std::size_t m = 0; m < r.density.size(); ++m)
    if (m != 15 && m != 5) others += r.density[m];
  EXPECT_EQ(others, 0.0);
  EXPECT_NEAR(r.density_edges.front(), -1.0, 1e-12);
  EXPECT_NEAR(r.density_edges.back(), 5.0, 1e-12);
}

}  // namespace
}  // namespace dem::measure
