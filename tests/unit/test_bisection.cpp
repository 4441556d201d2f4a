// Recursive coordinate bisection (parallel/bisection.hpp) and grain records (parallel/grain_records.hpp):
// no MPI needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/rng.hpp"
#include "parallel/bisection.hpp"
#include "parallel/grain_records.hpp"
#include "support/same_store.hpp"

namespace dem {
namespace {

// Points filling a cylinder of radius 13 and height 9 (the shape of the split-bottom cell).
std::vector<Vec3> cylinder_points(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec3> x;
  while (x.size() < n) {
    const Vec3 p{rng.uniform(-13.0, 13.0), rng.uniform(-13.0, 13.0), rng.uniform(0.0, 9.0)};
    if (p.x * p.x + p.y * p.y < 169.0) x.push_back(p);
  }
  return x;
}

std::vector<std::uint32_t> iota_ids(std::size_t n) {
  std::vector<std::uint32_t> id(n);
  std::iota(id.begin(), id.end(), 0u);
  return id;
}

TEST(Bisection, BalancesGrainCountsForAnyNumberOfParts) {
  const auto x = cylinder_points(6000, 3);
  for (int parts : {1, 2, 3, 4, 5, 7, 8, 64}) {
    const Bisection b = Bisection::fit(x, iota_ids(x.size()), parts);
    std::vector<int> count(static_cast<std::size_t>(parts), 0);
    for (const Vec3& p : x) ++count[static_cast<std::size_t>(b.owner(p))];
    const double ideal = static_cast<double>(x.size()) / parts;
    for (int c : count) EXPECT_NEAR(c, ideal, 1.0 + 1e-9) << parts << " parts";  // whole grains: +-1 per part
  }
}

TEST(Bisection, OwnerIsTheBoxThatHoldsThePoint) {
  const auto x = cylinder_points(2000, 5);
  const Bisection b = Bisection::fit(x, iota_ids(x.size()), 6);
  Rng rng(9);
  for (int k = 0; k < 5000; ++k) {
    const Vec3 p{rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0), rng.uniform(-5.0, 15.0)};
    const int o = b.owner(p);
    EXPECT_EQ(distance2(p, b.box(o)), 0.0);
    for (int r = 0; r < b.parts(); ++r)
      if (r != o && distance2(p, b.box(r)) == 0.0) {
        // Only a point on a shared face touches two boxes.
        const Box& q = b.box(r);
        EXPECT_TRUE(p.x == q.lo.x || p.x == q.hi.x || p.y == q.lo.y || p.y == q.hi.y || p.z == q.lo.z || p.z == q.hi.z);
      }
  }
}

// The cuts depend on the set of (point, id), not on its order: a restart and the uninterrupted run,
// which gather the grains in different orders, cut space alike. Grains on the axis and on a cut (equal
// coordinates) included.
TEST(Bisection, CutsDoNotDependOnTheOrderOfThePoints) {
  auto x = cylinder_points(999, 7);
  for (int k = 0; k < 40; ++k) x.push_back({0.0, 0.0, 0.5 + 0.2 * k});  // a column on the axis
  auto id = iota_ids(x.size());
  const Bisection a = Bisection::fit(x, id, 4);
  std::vector<std::size_t> perm(x.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::reverse(perm.begin(), perm.end());
  std::rotate(perm.begin(), perm.begin() + 100, perm.end());
  std::vector<Vec3> x2;
  std::vector<std::uint32_t> id2;
  for (std::size_t k : perm) {
    x2.push_back(x[k]);
    id2.push_back(id[k]);
  }
  const Bisection b = Bisection::fit(x2, id2, 4);
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(a.box(r).lo.x, b.box(r).lo.x);
    EXPECT_EQ(a.box(r).hi.x, b.box(r).hi.x);
    EXPECT_EQ(a.box(r).lo.y, b.box(r).lo.y);
    EXPECT_EQ(a.box(r).hi.y, b.box(r).hi.y);
  }
}

// More parts than grains (a process may own nothing): every box is a real box, the boxes tile space
// (each point has one owner) and box distances are symmetric, so two processes always agree on whether
// they are neighbours (an asymmetric pair would wait on each other forever).
TEST(Bisection, MorePartsThanGrainsGivesValidSymmetricBoxes) {
  Rng rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = trial % 5;
    std::vector<Vec3> x;
    for (std::size_t k = 0; k < n; ++k) x.push_back({rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 3.0), rng.uniform(0.5, 4.0)});
    const int parts = 2 + trial % 9;
    const Bisection b = Bisection::fit(x, iota_ids(n), parts);
    for (int a = 0; a < parts; ++a) {
      const Box& q = b.box(a);
      EXPECT_TRUE(q.lo.x <= q.hi.x && q.lo.y <= q.hi.y && q.lo.z <= q.hi.z) << "trial " << trial << " part " << a;
      for (int c = 0; c < parts; ++c) EXPECT_EQ(distance2(q, b.box(c)), distance2(b.box(c), q));
    }
    for (const Vec3& p : x) EXPECT_EQ(distance2(p, b.box(b.owner(p))), 0.0);
  }
}

TEST(Bisection, BoxDistance) {
  const Box a{{0, 0, 0}, {1, 1, 1}}, b{{2, 0, 0}, {3, 1, 1}}, c{{1, 1, 1}, {2, 2, 2}};
  EXPECT_DOUBLE_EQ(distance2(a, b), 1.0);
  EXPECT_DOUBLE_EQ(distance2(a, c), 0.0);
  EXPECT_DOUBLE_EQ(distance2(Vec3{-1, 2, 0.5}, a), 2.0);
}

TEST(GrainRecords, RoundTripEveryColumn) {
  ParticleStore p;
  p.add({0, 0, -0.5}, {}, 1.0, Family::frozen_rotating, 4);
  p.add({1, 2, 3}, {0.1, 0.2, 0.3}, 0.9, Family::mobile, 7);
  p.add({4, 5, 6}, {-1, 0, 1}, 1.1, Family::mobile, 9);
  p.enable_wall_history(2);
  p.w[1] = {1, 2, 3};
  p.f[2] = {4, 5, 6};
  p.t[1] = {7, 8, 9};
  p.x_ref[0] = {0.25, 0.5, -0.5};
  p.wall_shear[1][2] = {1e-3, 2e-3, 3e-3};
  std::vector<double> buf;
  for (std::size_t i = 0; i < p.size(); ++i) records::pack_grain(p, i, buf);
  EXPECT_EQ(buf.size(), 3 * records::grain_size(2));
  ParticleStore q;
  records::unpack_grains(buf.data(), 3, 2, q);
  q.n_frozen = 1;
  test::expect_same_store(p, q);

  const HistoryEntry e{pair_key(7, 4000000000u), {1.5, -2.5, 3.25}};
  std::vector<double> hb;
  records::pack_history(e, hb);
  const HistoryEntry back = records::unpack_history(hb.data());
  EXPECT_EQ(back.key, e.key);
  EXPECT_EQ(back.shear.y, e.shear.y);
}

TEST(GrainRecords, MergeKeepsFrozenInFrontAndByIdIsCanonical) {
  ParticleStore a, b;
  a.add({0, 0, 0}, {}, 1.0, Family::frozen_static, 5);
  a.add({1, 0, 0}, {}, 1.0, Family::mobile, 8);
  b.add({2, 0, 0}, {}, 1.0, Family::frozen_rotating, 2);
  b.add({3, 0, 0}, {}, 1.0, Family::mobile, 1);
  records::merge(a, b);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a.n_frozen, 2u);
  EXPECT_TRUE(is_frozen(a.family[0]) && is_frozen(a.family[1]));
  const ParticleStore c = records::by_id(a);
  EXPECT_EQ(c.id, (std::vector<std::uint32_t>{2, 5, 1, 8}));
  EXPECT_EQ(c.n_frozen, 2u);
}

}  // namespace
}  // namespace dem
