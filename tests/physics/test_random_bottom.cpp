// The random rough bottom (geometry.bottom = "random"): its holes are closed, and in the paper's flow it
// swallows no grain.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "scene/cell_bottom.hpp"
#include "scene/cell_run.hpp"
#include "sim/observer.hpp"

namespace dem {
namespace {

scene::CellConfig cell(double split_radius, double height) {
  scene::CellConfig c;
  c.split_radius = split_radius;
  c.outer_radius = 1.3018 * split_radius;
  c.fill_height = height;
  c.bottom = "random";
  return c;
}

TEST(RandomBottom, EveryPointOfTheLayerLiesWithinTheClearanceBoundAtEveryTurnOfTheDisk) {
  // Independent of the clearance grid the layer is filled on: 20,000 random points of the disk, each
  // against every bottom centre, with the rotating grains turned by several angles (the seam at R_s
  // changes as the disk turns). The bound is 0.75 d_b, met on a 0.02 d_b grid, so off the grid a point
  // can be up to 0.02 / sqrt(2) farther: tolerance 0.015 d_b.
  const scene::CellConfig c = cell(6.0, 2.4);
  ParticleStore p;
  Rng rng(3);
  scene::RandomBottomReport report;
  scene::add_cell_bottom(p, c, rng, &report);
  const double r_layer = c.outer_radius - 0.5;
  double worst = 0.0;
  for (const double turn : {0.0, 0.05, 0.3, 1.1, 2.9}) {
    std::vector<Vec3> centres(p.x.begin(), p.x.end());
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.family[i] == Family::frozen_rotating)
        centres[i] = {std::cos(turn) * p.x[i].x - std::sin(turn) * p.x[i].y, std::sin(turn) * p.x[i].x + std::cos(turn) * p.x[i].y, p.x[i].z};
    Rng probe(11);
    for (int k = 0; k < 20000; ++k) {
      const double r = r_layer * std::sqrt(probe.uniform(0.0, 1.0)), phi = probe.uniform(0.0, 2.0 * M_PI);
      const double x = r * std::cos(phi), y = r * std::sin(phi);
      double nearest = 1e9;
      for (const Vec3& c : centres) nearest = std::min(nearest, std::hypot(c.x - x, c.y - y));
      worst = std::max(worst, nearest);
    }
  }
  std::printf("[measured] random bottom R_s = 6: %zu grains (%zu filled into holes), largest clearance %.3f d "
              "(source floor layer %.3f d, %.3f per d^2)\n", p.size(), report.filled, worst,
              report.source.largest_clearance, report.source.per_area);
  EXPECT_LE(worst, 0.75 + 0.015);
  EXPECT_GT(report.source.largest_clearance, 0.9);  // the settled pack's floor layer did have open holes
  EXPECT_GT(report.filled, 0u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x[i].z, -0.5);  // tops at h = 0
    const bool inside = std::hypot(p.x[i].x, p.x[i].y) < c.split_radius;
    EXPECT_EQ(p.family[i], inside ? Family::frozen_rotating : Family::frozen_static);
  }
}

TEST(RandomBottom, SameSeedSameLayerOtherSeedAnother) {
  const scene::CellConfig c = cell(4.0, 2.0);
  ParticleStore a, b, other;
  Rng ra(5), rb(5), ro(6);
  scene::add_cell_bottom(a, c, ra);
  scene::add_cell_bottom(b, c, rb);
  scene::add_cell_bottom(other, c, ro);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a.x[i], b.x[i]);
  bool differs = other.size() != a.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i) differs = !(other.x[i] == a.x[i]);
  EXPECT_TRUE(differs);
}

// Tracks, every step, the largest overlap, and every 100 steps the lowest mobile centre.
class SwallowWatch final : public Observer {
 public:
  void observe(const Simulation& sim) override {
    overlap = std::max(overlap, sim.last_contacts().max_overlap_ratio);
    if (sim.step() % 100 != 0) return;
    const auto& p = sim.particles();
    for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) lowest = std::min(lowest, p.x[i].z);
  }
  bool reads_grains() const override { return true; }
  double overlap = 0.0, lowest = 1e9;
};

TEST(RandomBottom, SwallowsNoGrainIn300TauOfThePapersFlow) {
  // The hazard of a random frozen layer (issue 13): at R_s = 10 d, H = 0.4 R_s grains sank into its holes
  // and were ground at the split within 17-23 tau (shear3d) or 95 tau (LAMMPS). Here, under the default
  // guard, 300 tau of driving at the paper's Omega: no mobile centre below the layer's mean centre height
  // (z = -0.5), and the largest overlap below 2% of d (a sheared pack this deep reaches ~0.3%).
  scene::CellConfig c = cell(10.0, 4.0);
  Simulation sim = scene::build_cell(c);
  sim.start_drive(c.omega);
  SwallowWatch watch;
  sim.add_observer(&watch, 1);
  ASSERT_NO_THROW(sim.run(c.steps(300.0)));
  std::printf("[measured] random bottom, R_s = 10 d, H = 0.4 R_s, 300 tau: lowest mobile centre z = %.3f d, "
              "largest overlap %.4f d\n", watch.lowest, watch.overlap);
  EXPECT_GT(watch.lowest, -0.5);
  EXPECT_LT(watch.overlap, 0.02);
}

}  // namespace
}  // namespace dem
