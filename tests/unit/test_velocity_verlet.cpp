// The integrator's passes (integrate/velocity_verlet.cpp run the mobile grains kLanes at a time as flat
// doubles) against the one-grain form written out here: the same bits for every grain, block or tail,
// the same speed report (the first grain of the largest speed), and the same stop at the first grain
// whose speed or spin is not finite (the grains after it are not kicked).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "integrate/velocity_verlet.hpp"
#include "support/same_bits.hpp"

namespace dem {
namespace {

ParticleStore random_store(std::uint64_t seed, std::size_t n, std::size_t n_frozen) {
  Rng rng(seed);
  ParticleStore p;
  for (std::size_t i = 0; i < n; ++i) {
    const Family f = i < n_frozen ? Family::frozen_static : Family::mobile;
    p.add({rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(0, 5)}, {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)},
          rng.uniform(0.8, 1.2), f, static_cast<std::uint32_t>(i));
    p.w[i] = {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)};
    p.f[i] = {rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-50, 50)};
    p.t[i] = {rng.uniform(-9, 9), rng.uniform(-9, 9), rng.uniform(-9, 9)};
  }
  return p;
}

// The forms the passes had before they ran in lanes.
void kick_drift_one_by_one(ParticleStore& p, double dt) {
  const double half = 0.5 * dt;
  for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) {
    p.v[i] += (half * p.inv_mass[i]) * p.f[i];
    p.w[i] += (half * p.inv_inertia[i]) * p.t[i];
    p.x[i] += dt * p.v[i];
  }
}
integrate::SpeedReport kick_one_by_one(ParticleStore& p, double dt) {
  const double half = 0.5 * dt;
  integrate::SpeedReport r;
  for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) {
    p.v[i] += (half * p.inv_mass[i]) * p.f[i];
    p.w[i] += (half * p.inv_inertia[i]) * p.t[i];
    const double v2 = norm2(p.v[i]), w2 = norm2(p.w[i]);
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!(v2 <= r.max_v2) || !(w2 < inf)) {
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

using test::same_bits;

void expect_same_state(const ParticleStore& a, const ParticleStore& b, const std::string& what) {
  EXPECT_TRUE(same_bits(a.x, b.x)) << what << ": positions";
  EXPECT_TRUE(same_bits(a.v, b.v)) << what << ": velocities";
  EXPECT_TRUE(same_bits(a.w, b.w)) << what << ": spins";
}

// Stores of 0 to 3 blocks and 3 more mobile grains (every tail length, and shorter than a block),
// after 0, 1 or 5 frozen ones.
template <class F>
void for_each_layout(F f) {
  for (std::size_t n_frozen : {0u, 1u, 5u})
    for (std::size_t n_mobile = 0; n_mobile <= 3 * 8 + 3; ++n_mobile) f(n_frozen, n_frozen + n_mobile);
}

TEST(VelocityVerlet, KickDriftInBlocksEqualsOneGrainAtATime) {
  for_each_layout([](std::size_t n_frozen, std::size_t n) {
    ParticleStore a = random_store(n, n, n_frozen), b = a;
    integrate::kick_drift(a, 1e-4);
    kick_drift_one_by_one(b, 1e-4);
    expect_same_state(a, b, "n = " + std::to_string(n) + ", n_frozen = " + std::to_string(n_frozen));
  });
}

TEST(VelocityVerlet, KickInBlocksEqualsOneGrainAtATimeWithItsReport) {
  for_each_layout([](std::size_t n_frozen, std::size_t n) {
    ParticleStore a = random_store(n + 100, n, n_frozen), b = a;
    const integrate::SpeedReport ra = integrate::kick(a, 1e-4), rb = kick_one_by_one(b, 1e-4);
    const std::string what = "n = " + std::to_string(n) + ", n_frozen = " + std::to_string(n_frozen);
    expect_same_state(a, b, what);
    EXPECT_EQ(ra.index, rb.index) << what;
    EXPECT_EQ(std::memcmp(&ra.max_v2, &rb.max_v2, sizeof(double)), 0) << what << ": " << ra.max_v2 << " vs " << rb.max_v2;
  });
}

TEST(VelocityVerlet, ReportNamesTheFirstOfEqualSpeedsAndGrainZeroAtRest) {
  const std::size_t n = 40;
  for (std::size_t first : {0u, 3u, 9u, 17u})
    for (std::size_t second : {first + 1, first + 8, std::size_t{37}}) {
      ParticleStore p = random_store(7, n, 0);
      for (std::size_t i = 0; i < n; ++i) p.v[i] = {0.1, 0, 0}, p.f[i] = {};
      p.v[first] = p.v[second] = {0, 3, 0};  // one largest speed, twice
      EXPECT_EQ(integrate::kick(p, 1e-4).index, first) << first << ", " << second;
    }
  ParticleStore rest = random_store(8, n, 4);
  for (std::size_t i = 0; i < n; ++i) rest.v[i] = rest.f[i] = {};
  const integrate::SpeedReport r = integrate::kick(rest, 1e-4);
  EXPECT_EQ(r.index, 0u);
  EXPECT_EQ(r.max_v2, 0.0);
}

TEST(VelocityVerlet, KickStopsAtTheFirstGrainNotFiniteAsOneGrainAtATime) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Bad {
    const char* what;
    Vec3 force, torque;
  };
  const Bad bads[] = {{"NaN force", {nan, 0, 0}, {}},
                      {"infinite torque", {}, {0, 0, inf}},
                      {"speed whose square overflows", {0, 1e160, 0}, {}},
                      {"large but finite speed", {0, 0, 1e156}, {}}};  // past kSafeComponent (x dt/2), its square finite
  for (const Bad& bad : bads)
    for (std::size_t at : {2u, 8u, 13u, 31u, 33u}) {
      ParticleStore a = random_store(at, 35, 2), b = a;
      a.f[at] = b.f[at] = bad.force;
      a.t[at] = b.t[at] = bad.torque;
      const integrate::SpeedReport ra = integrate::kick(a, 1e-4), rb = kick_one_by_one(b, 1e-4);
      const std::string what = std::string(bad.what) + " at grain " + std::to_string(at);
      EXPECT_TRUE(same_bits(a.v, b.v) && same_bits(a.w, b.w)) << what;
      EXPECT_EQ(ra.index, rb.index) << what;
      EXPECT_EQ(ra.max_v2, rb.max_v2) << what;
    }
}

}  // namespace
}  // namespace dem
