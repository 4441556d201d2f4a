// Packing statistics against closed forms, and trimming one settled pack to several fill heights.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/rng.hpp"
#include "scene/insertion.hpp"
#include "scene/packing.hpp"
#include "support/assert_close.hpp"

namespace dem {
namespace {

TEST(PackingStats, SimpleCubicLatticeHasPiOverSix) {
  // Unit spheres on a cubic lattice of spacing 1 filling a square column: phi = pi/6 exactly for an
  // integer number of layers in the slab. The "container" is the circle of the same area as the column.
  ParticleStore p;
  const int n = 12, layers = 21;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        p.add({i - n / 2 + 0.5, j - n / 2 + 0.5, 0.5 + k}, {}, 1.0, Family::mobile, static_cast<std::uint32_t>(p.size()));
  const double radius = n / std::sqrt(std::numbers::pi);  // pi R^2 = n^2
  const scene::PackingStats s = scene::packing_stats(p, radius, 0.0);
  // Slab 0.2..0.8 of the top centre height (20.5): [4.1, 16.4) holds centres 4.5 .. 15.5, 12 layers in
  // 12.3 d: phi = 12 n^2 (pi/6) / (n^2 12.3).
  EXPECT_CLOSE_REL(s.bulk_fraction, 12.0 * std::numbers::pi / 6.0 / 12.3, 1e-12);
  // An even pack of that density holding all grains: V / (phi A).
  EXPECT_CLOSE_REL(s.surface_height, layers * n * n * std::numbers::pi / 6.0 / (s.bulk_fraction * n * n), 1e-12);
  EXPECT_EQ(s.mobile, static_cast<std::size_t>(layers * n * n));
}

TEST(Trim, OneSettledPackServesSeveralHeights) {
  ParticleStore p;
  p.add({0, 0, -0.5}, {}, 1.0, Family::frozen_static, 0);
  Rng rng(2);
  scene::InsertionParams ins;
  ins.container_radius = 4.0;
  ins.z_min = 0.55;
  ins.count = 400;
  scene::insert_grains(p, ins, rng, 1);
  const auto low = scene::trim_to_height(p, 3.0);
  const auto high = scene::trim_to_height(p, 6.0);
  EXPECT_EQ(low.n_frozen, 1u);
  EXPECT_EQ(high.n_frozen, 1u);
  EXPECT_LT(low.n_mobile(), high.n_mobile());
  EXPECT_LT(high.n_mobile(), p.n_mobile());
  for (std::size_t i = low.n_frozen; i < low.size(); ++i) EXPECT_LE(low.x[i].z, 3.0);
  std::size_t expected = 0;
  for (std::size_t i = p.n_frozen; i < p.size(); ++i) expected += p.x[i].z <= 6.0 ? 1 : 0;
  EXPECT_EQ(high.n_mobile(), expected);  // exactly the grains at or below H, none lost
}

}  // namespace
}  // namespace dem
