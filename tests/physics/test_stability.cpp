// Hard cases: each either stays stable with its invariants intact, or stops with a diagnosis.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "scene/bottom_layer.hpp"
#include "scene/cell_run.hpp"
#include "scene/insertion.hpp"
#include "scene/packing.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

std::string failure_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const StabilityError& e) {
    return e.what();
  }
  return "";
}

ParticleStore head_on(double v0, double gap) {
  ParticleStore p;
  p.add({-(1 + gap) / 2, 0, 0}, {v0 / 2, 0, 0}, 1.0, Family::mobile, 0);
  p.add({(1 + gap) / 2, 0, 0}, {-v0 / 2, 0, 0}, 1.0, Family::mobile, 1);
  return p;
}

TEST(Stability, TooLargeTimeStepStopsWithDiagnosis) {
  // dt = 0.02 at 5 d/tau: grains move 0.1 d per step, the overlap jumps past 5% of d.
  const std::string msg = failure_of([] {
    Simulation sim(head_on(5.0, 0.05), test::free_space(0.02));
    sim.run(100);
  });
  ASSERT_FALSE(msg.empty()) << "no StabilityError";
  EXPECT_NE(msg.find("overlap"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at step"), std::string::npos) << msg;
  EXPECT_NE(msg.find("grain id 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("try dt <="), std::string::npos) << msg;
}

TEST(Stability, NonFiniteVelocityStopsAtOnce) {
  Simulation sim(head_on(1.0, 0.5), test::free_space(1e-4));
  sim.run(10);
  sim.mutable_particles().v[1].y = std::numeric_limits<double>::quiet_NaN();
  const std::string msg = failure_of([&] { sim.run(1); });
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
  EXPECT_EQ(sim.step(), 11);  // stopped at the step that saw it, not later
}

TEST(Stability, NonFiniteSpinStopsAtOnce) {
  Simulation sim(head_on(1.0, 0.5), test::free_space(1e-4));
  sim.mutable_particles().w[0].z = std::numeric_limits<double>::infinity();
  const std::string msg = failure_of([&] { sim.run(1); });
  EXPECT_NE(msg.find("non-finite"), std::string::npos) << msg;
}

TEST(Stability, BadInitialOverlapIsRejectedBeforeTheFirstStep) {
  const std::string msg = failure_of([] { Simulation sim(head_on(0.0, -0.2), test::free_space(1e-4)); });
  EXPECT_NE(msg.find("overlap 20"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at step 0"), std::string::npos) << msg;
}

// A settled column of grains in a cylinder of radius `radius`.
Simulation column(double radius, std::size_t grains, SimulationParams sp, long settle_steps) {
  ParticleStore p;
  Rng rng(21);
  scene::InsertionParams ins;
  ins.container_radius = radius;
  ins.z_min = 0.55;
  ins.count = grains;
  scene::insert_grains(p, ins, rng, 0);
  sp.walls.cylinder = walls::CylinderWall{radius};
  sp.walls.floor = walls::PlaneWall{0.0};
  Simulation sim(std::move(p), sp);
  sim.run(settle_steps);
  return sim;
}

TEST(Stability, TallPackSettlesWithSmallOverlapsAndNoEscapes) {
  // 600 grains dropped from up to 73 d into a 5 d wide column settle ~30 d tall. Median contact overlap
  // is ~1.3e-3 d (F ~ 9 m g), but force chains wedged against the wall carry ~20x that (measured:
  // 9e-3 d, F ~ 170 m g, static). The invariant: overlaps stay under 2% of d, 2.5x inside the guard.
  SimulationParams sp;
  Simulation sim = column(2.5, 600, sp, 300000);
  const auto& p = sim.particles();
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_LT(std::hypot(p.x[i].x, p.x[i].y), 2.5);
    EXPECT_GT(p.x[i].z, 0.0);
    top = std::max(top, p.x[i].z);
  }
  std::printf("[measured] tall column: top %.1f d, max overlap %.2e d, KE/grain %.2e\n", top,
              sim.last_contacts().max_overlap_ratio, sim.kinetic_energy_per_mobile());
  EXPECT_GT(top, 25.0);
  EXPECT_LT(sim.last_contacts().max_overlap_ratio, 0.02);
  EXPECT_LT(sim.kinetic_energy_per_mobile(), 1e-2);
}

double mechanical_energy(const Simulation& sim) {
  const auto& p = sim.particles();
  double e = 0.0;
  for (std::size_t i = p.n_frozen; i < p.size(); ++i)
    e += 0.5 * p.mass[i] * norm2(p.v[i]) + 0.5 / p.inv_inertia[i] * norm2(p.w[i]) + p.mass[i] * p.x[i].z;
  return e;
}

TEST(Stability, StiffContactsWithResolvedTimeStepNeverCreateEnergy) {
  // k_n 100x the paper's: the contact time shrinks by 100^{2/5} = 6.3; dt = 1e-5 still gives ~290
  // steps per contact at 1 d/tau. With the same gamma_n the contacts are nearly elastic (the pack
  // keeps bouncing), so the invariant is energy: the grains start apart and at rest, every force is
  // conservative or dissipative, so kinetic + potential energy may never exceed its start value
  // (elastic energy only lowers it). 1e-6 relative allows for integration error.
  SimulationParams sp;
  sp.dt = 1e-5;
  sp.contact.k_n = 2e7;
  sp.contact.k_t = 2e7 * 2.0 / 7.0;
  Simulation sim = column(3.0, 150, sp, 0);
  const double e0 = mechanical_energy(sim);
  double e_max = e0, overlap_max = 0.0;
  for (int k = 0; k < 300; ++k) {
    sim.run(2000);
    e_max = std::max(e_max, mechanical_energy(sim));
    overlap_max = std::max(overlap_max, sim.last_contacts().max_overlap_ratio);
  }
  std::printf("[measured] stiff pack over 6 tau: E_max / E_0 - 1 = %.2e, E_end / E_0 = %.3f, max overlap %.2e d\n",
              e_max / e0 - 1.0, mechanical_energy(sim) / e0, overlap_max);
  EXPECT_LE(e_max, e0 * (1.0 + 1e-6));
  EXPECT_LT(mechanical_energy(sim), 0.9 * e0);  // and it did fall and dissipate
  EXPECT_LT(overlap_max, 0.01);
}

TEST(Stability, GrainWedgedAtTheSplitStaysBoundedUnderTheDrive) {
  // The failure seen in LAMMPS: a grain sunk into the bottom at r = R_s is ground between rotating and
  // resting bottom grains and shot out. Here one grain is pressed into the seam (2% overlap), a pack
  // is poured over it and the disk is turned 1.5 rad, 7x faster than the paper's Omega. The guard
  // checks every step; at the end nothing is fast, inside the layer, or outside the cell.
  scene::CellConfig c;
  c.split_radius = 4.0;
  c.outer_radius = 1.3018 * 4.0;
  ParticleStore p;
  Rng rng(5);
  const std::size_t n_bottom = scene::add_ring_bottom(p, {c.split_radius, c.outer_radius, 1.0, -0.5}, rng, 0);
  double rho = 1e9;  // horizontal distance from (R_s, 0) to the nearest bottom centre
  for (std::size_t i = 0; i < p.size(); ++i) rho = std::min(rho, std::hypot(p.x[i].x - c.split_radius, p.x[i].y));
  const double z = -0.5 + std::sqrt(std::max(0.0, 1.0 - rho * rho)) - 0.02;
  p.add({c.split_radius, 0, z}, {}, 1.0, Family::mobile, static_cast<std::uint32_t>(n_bottom));
  scene::InsertionParams ins;
  ins.container_radius = c.outer_radius;
  ins.z_min = z + 1.2;
  ins.count = 250;
  scene::insert_grains(p, ins, rng, static_cast<std::uint32_t>(n_bottom + 1));
  Simulation sim(std::move(p), scene::simulation_params(c));
  sim.run(30000);
  sim.start_drive(0.1);
  ASSERT_NO_THROW(sim.run(150000));
  const auto& q = sim.particles();
  double vmax = 0.0, zmin = 1e9;
  for (std::size_t i = q.n_frozen; i < q.size(); ++i) {
    vmax = std::max(vmax, norm(q.v[i]));
    zmin = std::min(zmin, q.x[i].z);
    EXPECT_LT(std::hypot(q.x[i].x, q.x[i].y), c.outer_radius);
  }
  std::printf("[measured] wedged grain: start depth %.3f d, after 1.5 rad lowest centre %.3f d, max speed %.3f d/tau\n", z,
              zmin, vmax);
  EXPECT_LT(vmax, 1.0);
  EXPECT_GT(zmin, -0.1);  // nothing sank into the layer (centres at -0.5)
}

}  // namespace
}  // namespace dem

namespace dem {
namespace {

TEST(Stability, GrainGroundAtASparseSplitIsDiagnosedAsSuch) {
  // The rings bottom made sparse near the split (every other grain of the three rings around R_s
  // removed): holes a grain drops through to the floor, in the bottom's plane, between rotating and
  // resting bottom grains. Turned fast (Omega = 0.5), a grain there is crushed; the guard must say so,
  // and must not propose a time step (none would help).
  scene::CellConfig c;
  c.split_radius = 4.0;
  c.outer_radius = 1.3018 * 4.0;
  ParticleStore p;
  Rng rng(7);
  scene::add_ring_bottom(p, {c.split_radius, c.outer_radius, 1.0, -0.5}, rng, 0);
  std::vector<bool> keep(p.size(), true);
  int near_split = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(std::hypot(p.x[i].x, p.x[i].y) - c.split_radius) < 1.5) keep[i] = (near_split++ % 2 == 0);
  p.remove_if_not(keep);
  const auto n_bottom = static_cast<std::uint32_t>(p.size());
  scene::InsertionParams ins;
  ins.container_radius = c.outer_radius;
  ins.z_min = 0.6;
  ins.count = 300;
  scene::insert_grains(p, ins, rng, n_bottom);
  Simulation sim(std::move(p), scene::simulation_params(c));
  const std::string msg = failure_of([&] {
    sim.run(30000);
    sim.start_drive(0.5);
    sim.run(400000);
  });
  std::printf("[measured] sparse split: %s\n", msg.c_str());
  ASSERT_FALSE(msg.empty()) << "the sparse bottom did not grind a grain within 40 tau";
  EXPECT_NE(msg.find("grain ground at the split between rotating and resting bottom grains"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("try dt"), std::string::npos) << msg;
}

}  // namespace
}  // namespace dem
