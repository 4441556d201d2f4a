// The Verlet list built from linked cells against a brute-force O(N^2) search (cf. CabanaMD's
// tstNeighbor), over random polydisperse configurations with frozen grains.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <utility>

#include "core/rng.hpp"
#include "neighbor/neighbor_list.hpp"

namespace dem {
namespace {

ParticleStore random_grains(std::uint64_t seed, std::size_t n, std::size_t n_frozen, double box) {
  Rng rng(seed);
  ParticleStore p;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x{rng.uniform(-box, box), rng.uniform(-box, box), rng.uniform(0, 0.5 * box)};
    const Family f = i < n_frozen ? Family::frozen_static : Family::mobile;
    p.add(x, {}, rng.uniform(0.7, 1.3), f, static_cast<std::uint32_t>(i));
  }
  return p;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force(const ParticleStore& p, double skin) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t a = 0; a < p.size(); ++a)
    for (std::uint32_t b = a + 1; b < p.size(); ++b) {
      if (is_frozen(p.family[a]) && is_frozen(p.family[b])) continue;
      const double reach = p.radius[a] + p.radius[b] + skin;
      if (norm2(p.x[a] - p.x[b]) < reach * reach) out.insert({a, b});
    }
  return out;
}

TEST(NeighborList, MatchesBruteForceOnRandomConfigurations) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    for (double box : {2.0, 6.0, 15.0}) {
      const ParticleStore p = random_grains(seed, 600, 150, box);
      NeighborList nl(0.2, true);
      nl.build(p);
      std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
      for (std::size_t k = 0; k < nl.size(); ++k) {
        EXPECT_LT(nl.first()[k], nl.second()[k]);
        EXPECT_TRUE(listed.insert({nl.first()[k], nl.second()[k]}).second) << "duplicate pair";
      }
      const auto expected = brute_force(p, 0.2);
      EXPECT_EQ(listed, expected) << "seed " << seed << " box " << box;
      EXPECT_GT(expected.size(), 0u);
    }
  }
}

TEST(NeighborList, StrayGrainFarAwayDoesNotBreakTheGrid) {
  ParticleStore p = random_grains(9, 200, 0, 4.0);
  p.x[5] = {0, 0, 1e6};  // a grain that flew off: the grid must stay small and the list correct
  NeighborList nl(0.2, false);
  nl.build(p);
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::size_t k = 0; k < nl.size(); ++k) listed.insert({nl.first()[k], nl.second()[k]});
  EXPECT_EQ(listed, brute_force(p, 0.2));
  EXPECT_LE(static_cast<double>(nl.grid().nx()) * nl.grid().ny() * nl.grid().nz(), 8.0 * 200);
}

TEST(NeighborList, RebuildTriggersAtHalfTheSkin) {
  ParticleStore p = random_grains(3, 50, 0, 4.0);
  NeighborList nl(0.2, false);
  nl.build(p);
  p.x[7].x += 0.099;
  EXPECT_FALSE(nl.needs_rebuild(p));
  p.x[7].x += 0.002;
  EXPECT_TRUE(nl.needs_rebuild(p));
}

TEST(NeighborList, RebuildCheckSeesEachGrainAsOneByOne) {
  // The check runs kLanes grains at a time: a mobile grain anywhere, block or tail, past the limit (or
  // NaN) asks for a rebuild, and one just within it does not; a frozen one only if it is the rotating
  // disk's and past the limit (a NaN there is not seen: the one-grain form's `>`).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t n : {3u, 20u, 37u})
    for (std::size_t n_frozen : {std::size_t{2}, n / 2}) {
      ParticleStore p = random_grains(n, n, n_frozen, 4.0);
      for (std::size_t i = 0; i < n_frozen; ++i) p.family[i] = i % 3 == 1 ? Family::frozen_static : Family::frozen_rotating;
      NeighborList nl(0.2, false);
      nl.build(p);
      const double limit2 = 0.25 * 0.2 * 0.2;
      for (std::size_t i = 0; i < n; ++i)
        for (int axis = 0; axis < 3; ++axis)
          for (double step : {0.099, 0.1001, nan, -0.08}) {
            ParticleStore moved = p;
            Vec3 d{};
            (axis == 0 ? d.x : axis == 1 ? d.y : d.z) = step;
            // -0.08: along this axis and the next, each within the limit alone, past it together
            // (0.0128 > 0.01): the grain's components must be summed together.
            if (step == -0.08) (axis == 0 ? d.y : axis == 1 ? d.z : d.x) = 0.08;
            moved.x[i] += d;
            const double d2 = norm2(moved.x[i] - p.x[i]);
            const bool expected = i >= n_frozen ? !(d2 <= limit2) : p.family[i] == Family::frozen_rotating && d2 > limit2;
            EXPECT_EQ(nl.needs_rebuild(moved), expected) << "grain " << i << " of " << n << " (" << n_frozen << " frozen), axis "
                                                         << axis << ", step " << step;
          }
    }
}

TEST(NeighborList, FrictionlessListStoresNoHistory) {
  const ParticleStore p = random_grains(4, 300, 0, 4.0);
  NeighborList nl(0.2, false);
  nl.build(p);
  EXPECT_GT(nl.size(), 0u);
  EXPECT_EQ(nl.shear().size(), 0u);
}

}  // namespace
}  // namespace dem
