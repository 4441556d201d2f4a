// The split-bottom drive: grains on the inner disk turn with it, grains on the outer ring do not.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.hpp"
#include "scene/bottom_layer.hpp"
#include "scene/cell_run.hpp"
#include "scene/packing.hpp"
#include "support/assert_close.hpp"

#include "support/same_bits.hpp"

namespace dem {
namespace {

TEST(RotatingBottom, GrainRestingOnTheDiskCoRotatesAtOmega) {
  // A grain sitting in a hollow of the rotating rings is carried rigidly: its angular velocity about
  // the axis averages to Omega. 1%: the grain rocks in its hollow (~1e-3 d) while it starts up.
  scene::CellConfig c;
  c.split_radius = 4.0;
  c.outer_radius = 1.3018 * 4.0;
  ParticleStore p;
  Rng rng(1);
  scene::add_ring_bottom(p, {c.split_radius, c.outer_radius, 1.0, -0.5}, rng, 0);
  // Put the grain into the deepest hollow near (2, 0): the point farthest from every bottom centre
  // (a Voronoi vertex, so it rests on three grains), at the height where it just touches them.
  double best = 0.0, hx = 0.0, hy = 0.0;
  for (double y = -0.6; y <= 0.6; y += 0.005)
    for (double x = 1.4; x <= 2.6; x += 0.005) {
      double nearest = 1e9;
      for (std::size_t i = 0; i < p.size(); ++i) nearest = std::min(nearest, std::hypot(p.x[i].x - x, p.x[i].y - y));
      if (nearest > best) best = nearest, hx = x, hy = y;
    }
  p.add({hx, hy, -0.5 + std::sqrt(1.0 - best * best) + 1e-3}, {}, 1.0, Family::mobile, 100000);
  // With the paper's weak damping (e ~ 0.97) a grain rattles in its hollow for tens of tau, so it is
  // first brought to rest under heavy damping, then the paper's law takes over.
  SimulationParams heavy = scene::simulation_params(c);
  heavy.contact.gamma_n = 5000.0;
  Simulation rest(std::move(p), heavy);
  rest.run(20000);
  Simulation sim(rest.particles(), scene::simulation_params(c));
  sim.run(10000);
  const std::size_t g = sim.particles().size() - 1;
  const double r_start = std::hypot(sim.particles().x[g].x, sim.particles().x[g].y);
  sim.start_drive(c.omega);
  sim.run(20000);  // start-up
  double sum = 0.0;
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    sim.run(100);
    const Vec3& x = sim.particles().x[g];
    const Vec3& v = sim.particles().v[g];
    sum += (x.x * v.y - x.y * v.x) / (x.x * x.x + x.y * x.y);
  }
  const double r_end = std::hypot(sim.particles().x[g].x, sim.particles().x[g].y);
  test::report("grain on disk: omega / Omega", sum / n / c.omega, 1.0);
  EXPECT_CLOSE_REL(sum / n, c.omega, 0.01);
  EXPECT_NEAR(r_end, r_start, 0.05);  // carried, not flung out
}

TEST(RotatingBottom, ShallowPackTurnsWithTheDiskAndRestsOverTheRing) {
  // H ~ 0.1 R_s: the shear band is narrow and sits at r = R_s (Fenistein et al., Nature 425, 256
  // (2003)), so the pack over the disk turns nearly rigidly and the pack over the ring nearly rests.
  // Measured on the whole pack: one radial bin spanning r < 0.6 R_s (per-bin values within 1 d of the
  // axis rest on ~3 grains and scatter by ~10%), and 1 d bins over the ring.
  scene::CellConfig c;
  c.split_radius = 10.0;
  c.outer_radius = 13.018;
  c.fill_height = 1.2;
  Simulation sim = scene::build_cell(c);
  const auto packing = scene::packing_stats(sim.particles(), c.outer_radius, 0.0);
  sim.start_drive(c.omega);
  sim.run(30000);  // 3 tau of spin-up
  measure::OmegaGrid g;
  g.r_max = c.outer_radius;
  g.h_max = 4.0;
  g.dh = 4.0;
  g.surface_height = packing.surface_height;
  g.surface_depth = 5.0;  // the whole pack
  g.dr = 0.6 * c.split_radius;
  measure::OmegaField inner(g, 20);
  g.dr = 1.0;
  measure::OmegaField ring(g, 20);
  sim.add_observer(&inner, 1000);
  sim.add_observer(&ring, 1000);
  sim.run(60000);  // 6 tau, 60 samples in 3 blocks
  const auto in = inner.result(), out = ring.result();
  double outer_max = -1e9;
  for (std::size_t k = 0; k < out.surface_omega.size(); ++k)
    if (0.5 * (out.r_edges[k] + out.r_edges[k + 1]) > 1.1 * c.split_radius && !std::isnan(out.surface_omega[k]))
      outer_max = std::max(outer_max, out.surface_omega[k] / c.omega);
  std::printf("[measured] shallow pack (H = %.2f R_s): omega/Omega over r < 0.6 R_s = %.3f +- %.3f; max over r > 1.1 R_s = %.3f\n",
              packing.surface_height / c.split_radius, in.surface_omega[0] / c.omega, in.surface_err[0] / c.omega,
              outer_max);
  EXPECT_GT(in.surface_omega[0] / c.omega, 0.9);
  EXPECT_LT(outer_max, 0.1);
  // The grains resist the disk: the torque they exert on it opposes Omega, and is resolved.
  std::printf("[measured] torque on the disk: %.2f +- %.2f m g d\n", in.drive_torque, in.drive_torque_err);
  EXPECT_LT(in.drive_torque, 0.0);
  EXPECT_LT(in.drive_torque_err, 0.5 * std::fabs(in.drive_torque));
}

using test::same_bits;

scene::CellConfig tiny_cell(std::uint64_t seed) {
  scene::CellConfig c;
  c.split_radius = 4.0;
  c.outer_radius = 1.3018 * 4.0;
  c.fill_height = 2.0;
  c.transient_time = 0.5;
  c.average_time = 1.0;
  c.blocks = 2;
  c.seed = seed;
  return c;
}

TEST(Determinism, SameSpecAndSeedGiveBitwiseIdenticalFields) {
  const auto a = scene::run_cell(tiny_cell(3));
  const auto b = scene::run_cell(tiny_cell(3));
  EXPECT_TRUE(same_bits(a.omega.omega, b.omega.omega));
  EXPECT_TRUE(same_bits(a.omega.omega_err, b.omega.omega_err));
  EXPECT_TRUE(same_bits(a.omega.packing_fraction, b.omega.packing_fraction));
  EXPECT_TRUE(same_bits(a.omega.surface_omega, b.omega.surface_omega));
  EXPECT_TRUE(same_bits(a.omega.axial_omega, b.omega.axial_omega));
  EXPECT_EQ(a.packing.mobile, b.packing.mobile);
  // ...and the comparison can tell runs apart: another seed gives another packing and field.
  const auto c = scene::run_cell(tiny_cell(4));
  EXPECT_FALSE(same_bits(a.omega.omega, c.omega.omega));
}

TEST(Polydispersity, PolydisperseCellRunsAndSizesSpanTheRange) {
  // Diameters uniform in [0.8, 1.2] d: the cell fills, settles and is driven like a monodisperse one.
  scene::CellConfig c = tiny_cell(8);
  c.polydispersity = 0.2;
  scene::SettleReport settle;
  Simulation sim = scene::build_cell(c, &settle);
  const auto& p = sim.particles();
  double d_min = 1e9, d_max = 0.0;
  for (std::size_t i = p.n_frozen; i < p.size(); ++i) {
    d_min = std::min(d_min, 2 * p.radius[i]);
    d_max = std::max(d_max, 2 * p.radius[i]);
  }
  EXPECT_GE(d_min, 0.8);
  EXPECT_LE(d_max, 1.2);
  EXPECT_GT(d_max - d_min, 0.3);
  sim.start_drive(c.omega);
  ASSERT_NO_THROW(sim.run(5000));
  const auto stats = scene::packing_stats(sim.particles(), c.outer_radius, 0.0);
  EXPECT_GT(stats.bulk_fraction, 0.4);
  EXPECT_LT(stats.bulk_fraction, 0.74);
}

}  // namespace
}  // namespace dem
