// The omega(r, h) estimator sum (r x v)_z / sum r^2 on imposed velocity fields, and the block errors
// (the blocking analysis itself: test_blocking.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "measure/omega_field.hpp"
#include "sim/simulation.hpp"
#include "support/assert_close.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

// Non-overlapping grains on a jittered lattice filling r < 8, 0 < z < 6, with v = omega(r) z x r.
template <class OmegaOfR>
Simulation imposed_rotation(OmegaOfR omega_of_r, bool grain_on_axis) {
  Rng rng(5);
  ParticleStore p;
  std::uint32_t id = 0;
  if (grain_on_axis) p.add({0, 0, 0.6}, {}, 1.0, Family::mobile, id++);
  for (int iz = 0; iz < 5; ++iz)
    for (int iy = -8; iy <= 8; ++iy)
      for (int ix = -8; ix <= 8; ++ix) {
        Vec3 x{1.2 * ix + rng.uniform(-0.05, 0.05), 1.2 * iy + rng.uniform(-0.05, 0.05), 0.6 + 1.2 * iz};
        if (grain_on_axis && ix == 0 && iy == 0 && iz == 0) continue;
        const double r = std::hypot(x.x, x.y);
        if (r > 7.8) continue;
        const double w = omega_of_r(r);
        p.add(x, {-w * x.y, w * x.x, 0}, 1.0, Family::mobile, id++);
      }
  return Simulation(std::move(p), test::free_space(1e-4));
}

measure::OmegaGrid grid() {
  measure::OmegaGrid g;
  g.r_max = 8.0;
  g.h_max = 6.0;
  g.dr = 0.5;
  g.dh = 1.2;
  g.surface_height = 6.0;
  g.surface_depth = 6.0;
  g.axis_radius = 1.0;
  return g;
}

TEST(OmegaBinning, RecoversRigidRotationExactlyIncludingGrainOnAxis) {
  const double omega = 0.014;
  for (bool on_axis : {false, true}) {
    Simulation sim = imposed_rotation([&](double) { return omega; }, on_axis);
    // Bins wide enough (dr = 1.5 > lattice spacing) that the on-axis grain shares its bins with others.
    measure::OmegaGrid g = grid();
    g.dr = 1.5;
    g.axis_radius = 1.5;
    measure::OmegaField field(g, 1);
    for (int k = 0; k < 4; ++k) field.observe(sim);  // 4 blocks of one sample
    const auto res = field.result();
    int filled = 0;
    for (std::size_t b = 0; b < res.omega.size(); ++b) {
      if (res.count[b] == 0) continue;
      ++filled;
      EXPECT_CLOSE_REL(res.omega[b], omega, 1e-13);  // round-off only
      EXPECT_NEAR(res.omega_err[b], 0.0, 1e-15);
    }
    EXPECT_GT(filled, 20);
    for (double w : res.axial_omega) {
      if (!std::isnan(w)) {
        EXPECT_CLOSE_REL(w, omega, 1e-13);
      }
    }
    EXPECT_CLOSE_REL(res.axial_omega[0], omega, 1e-13);  // the bin with the on-axis grain is defined
  }
}

TEST(OmegaBinning, GrainAloneOnTheAxisGivesUndefinedNotInfinite) {
  // A grain exactly on the axis has no lever arm: alone in a bin, omega is undefined (NaN) - never
  // the Inf or 0 a v_theta / r estimator would produce.
  ParticleStore p;
  p.add({0, 0, 0.6}, {0.1, 0, 0}, 1.0, Family::mobile, 0);
  Simulation sim(std::move(p), test::free_space(1e-4));
  measure::OmegaField field(grid(), 1);
  field.observe(sim);
  field.observe(sim);
  const auto res = field.result();
  EXPECT_TRUE(std::isnan(res.axial_omega[0]));
  EXPECT_DOUBLE_EQ(res.axial_count[0], 1.0);
}

TEST(OmegaBinning, RecoversImposedProfileWithinBinResolution) {
  // omega(r) = 0.5 - 0.5 erf((r - 5)/1.5): the bin value is an r^2-weighted mean of omega over the
  // bin, so it may differ from omega(r_centre) by at most max|omega'| dr / 2 = 0.376 * 0.25 = 0.094.
  auto f = [](double r) { return 0.5 - 0.5 * std::erf((r - 5.0) / 1.5); };
  Simulation sim = imposed_rotation(f, false);
  measure::OmegaField field(grid(), 1);
  field.observe(sim);
  field.observe(sim);
  const auto res = field.result();
  const double bound = 1.0 / (1.5 * std::sqrt(M_PI)) * 0.25;
  double worst = 0.0;
  for (std::size_t k = 0; k < res.surface_omega.size(); ++k) {
    if (std::isnan(res.surface_omega[k])) continue;
    const double rc = 0.5 * (res.r_edges[k] + res.r_edges[k + 1]);
    worst = std::max(worst, std::fabs(res.surface_omega[k] - f(rc)));
  }
  std::printf("[measured] imposed erf profile: worst bin deviation %.4f (bound %.4f)\n", worst, bound);
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.0);
}

TEST(OmegaBinning, HeightBinsAndPackingFractionPerBin) {
  // omega depending on height only, omega = 0.01 * (layer index + 1): each height bin of the field and
  // of the axial profile must return its own layer's value exactly; and the packing fraction of every
  // field bin equals an independent count of the centres in it times the grain volume over the bin volume.
  Rng rng(9);
  ParticleStore p;
  for (int iz = 0; iz < 5; ++iz)
    for (int iy = -6; iy <= 6; ++iy)
      for (int ix = -6; ix <= 6; ++ix) {
        const Vec3 x{1.2 * ix + rng.uniform(-0.05, 0.05), 1.2 * iy + rng.uniform(-0.05, 0.05), 0.6 + 1.2 * iz};
        if (std::hypot(x.x, x.y) > 7.5) continue;
        const double w = 0.01 * (iz + 1);
        p.add(x, {-w * x.y, w * x.x, 0}, 1.0, Family::mobile, static_cast<std::uint32_t>(p.size()));
      }
  Simulation sim(p, test::free_space(1e-4));
  measure::OmegaGrid g = grid();
  g.dr = 1.5;
  g.axis_radius = 1.5;
  measure::OmegaField field(g, 1);
  field.observe(sim);
  field.observe(sim);
  const auto res = field.result();
  const std::size_t nr = res.r_edges.size() - 1;
  for (std::size_t ih = 0; ih < 5; ++ih) {
    EXPECT_CLOSE_REL(res.axial_omega[ih], 0.01 * (ih + 1), 1e-12);
    for (std::size_t ir = 0; ir < nr; ++ir) {
      const std::size_t b = ih * nr + ir;
      double n = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = std::hypot(p.x[i].x, p.x[i].y);
        if (r >= res.r_edges[ir] && r < res.r_edges[ir + 1] && p.x[i].z >= res.h_edges[ih] && p.x[i].z < res.h_edges[ih + 1]) n += 1;
      }
      const double volume = M_PI * (std::pow(res.r_edges[ir + 1], 2) - std::pow(res.r_edges[ir], 2)) * g.dh;
      EXPECT_CLOSE_REL(res.packing_fraction[b], n * M_PI / 6.0 / volume, 1e-12);
      if (n > 0) {
        EXPECT_CLOSE_REL(res.omega[b], 0.01 * (ih + 1), 1e-12);
      }
    }
  }
  EXPECT_DOUBLE_EQ(res.r_edges.back(), g.r_max);  // the last bin ends at the wall
}

TEST(BlockAverage, ErrorMatchesTheSpreadOfIndependentBlocks) {
  // Blocks (of one sample each) of independent noise with std s: both standard errors must be
  // s / sqrt(B). With B = 800 the fixed-block estimate scatters by 1/sqrt(2B) = 2.5%: 10% is 4 of those.
  // The blocking one is taken where B_k^3 > 2 * 800 (SE_k/SE_0)^4, for white noise from B_k = 16 (50
  // blocks, scatter 1/sqrt(2 * 49) = 10%) or 32 (25 blocks, 14%): 35% is 2.5 sigma at worst (white noise
  // at length: test_blocking).
  Rng rng(3);
  const int blocks = 800;
  const double s = 0.2;
  measure::BlockRatio acc(1);
  for (int b = 0; b < blocks; ++b) {
    // q = 1 + s * (uniform noise of unit variance)
    const double q = 1.0 + s * std::sqrt(12.0) * (rng.uniform() - 0.5);
    acc.add(0, q * 3.0, 3.0);
    acc.end_sample();
    acc.end_block();
  }
  const auto res = acc.result();
  EXPECT_NEAR(res.mean[0], 1.0, 4 * s / std::sqrt(blocks));
  EXPECT_CLOSE_REL(res.error_fixed[0], s / std::sqrt(blocks), 0.10);
  dem::test::report("blocking SE of 800 independent samples", res.error[0], s / std::sqrt(blocks));
  EXPECT_CLOSE_REL(res.error[0], s / std::sqrt(blocks), 0.35);
  EXPECT_EQ(res.plateau[0], 1.0);
}

TEST(BlockAverage, EmptyBinsAreNaNNotZero) {
  measure::BlockRatio acc(2);
  for (int k = 0; k < 4; ++k) {
    acc.add(0, 1.0, 2.0);
    acc.end_sample();
    acc.end_block();
  }
  const auto res = acc.result();
  EXPECT_DOUBLE_EQ(res.mean[0], 0.5);
  EXPECT_EQ(res.error[0], 0.0);  // a constant ratio: no spread at any level
  EXPECT_TRUE(std::isnan(res.mean[1]));
  EXPECT_TRUE(std::isnan(res.error[1]));
  EXPECT_TRUE(std::isnan(res.error_fixed[1]));
  EXPECT_TRUE(std::isnan(res.inefficiency[1]));
  EXPECT_EQ(res.plateau[1], 0.0);
}

TEST(BlockAverage, MeanKeepsTheBitsOfTheFixedBlockSums) {
  // The mean is sum num / sum den over the fixed blocks, summed grain by grain as before the blocking
  // analysis: the blocking tree (fed per sample) must not change a bit of it.
  Rng rng(11);
  measure::BlockRatio acc(3);
  std::vector<double> block_num(3, 0.0), block_den(3, 0.0), total_num(3, 0.0), total_den(3, 0.0);
  for (int sample = 1; sample <= 60; ++sample) {
    for (int grain = 0; grain < 7; ++grain) {
      const std::size_t b = static_cast<std::size_t>(grain % 3);
      const double n = rng.uniform(-1.0, 1.0) / 3.0, d = rng.uniform(0.1, 2.0) / 7.0;
      acc.add(b, n, d);
      block_num[b] += n;
      block_den[b] += d;
    }
    acc.end_sample();
    if (sample % 6 == 0) {
      acc.end_block();
      for (std::size_t b = 0; b < 3; ++b) total_num[b] += block_num[b], total_den[b] += block_den[b], block_num[b] = block_den[b] = 0.0;
    }
  }
  const auto res = acc.result();
  for (std::size_t b = 0; b < 3; ++b) EXPECT_EQ(res.mean[b], total_num[b] / total_den[b]);
}

}  // namespace
}  // namespace dem
