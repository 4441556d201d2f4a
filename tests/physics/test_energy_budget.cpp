// The energy budget (sim/energy_budget.hpp): in a driven cell the disk's work is accounted for by
// dissipation and the change of kinetic, gravitational and elastic energy; without damping and friction
// the total is conserved up to the integrator's error, which is second order in dt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "scene/cell_run.hpp"
#include "scene/insertion.hpp"
#include "support/same_bits.hpp"

namespace dem {
namespace {

scene::CellConfig small_cell() {
  scene::CellConfig c;
  c.split_radius = 4.0;  // at 3 d the rings bottom leaves a hole near the split a grain sinks through
  c.outer_radius = 1.3018 * 4.0;
  c.fill_height = 2.4;
  c.omega = 0.1;  // 7x the paper's, so that 100 tau of driving turns the disk 1.6 rad
  c.seed = 3;
  return c;
}

// The budget's tally evaluates each contact in double: a simulation with single-precision contacts
// refuses to keep one (the spec refuses the pair of keys too: test_cell_spec_consistency).
TEST(EnergyBudget, RefusedForSinglePrecisionContacts) {
  scene::CellConfig c = small_cell();
  c.contact.precision = "single";
  Simulation sim = scene::build_cell(c);
  EXPECT_THROW(sim.enable_energy_budget(), InputError);
  EXPECT_EQ(sim.energy_budget(), nullptr);
}

TEST(EnergyBudget, DrivenCellClosesToOnePercentOfTheDriveWork) {
  // 10^6 steps (100 tau) of the paper's contact law in a 4 d cell, from the settled pack. Each term is
  // computed on its own (contact/contact_energy.hpp); their balance is not built in. Tolerance 1% of the
  // drive's work, the aim: the residual is first order in dt (the test below shows why), and at the
  // paper's dt = 1e-4 it is a fraction of a percent (the residual printed below is the measurement).
  const scene::CellConfig c = small_cell();
  Simulation sim = scene::build_cell(c);
  sim.start_drive(c.omega);
  sim.enable_energy_budget();
  sim.run(1000000);
  const EnergyBudget& e = *sim.energy_budget();
  const double kinetic = e.now.kinetic_translational + e.now.kinetic_rotational - e.start.kinetic_translational -
                         e.start.kinetic_rotational;
  const double elastic =
      e.now.elastic_normal + e.now.elastic_tangential - e.start.elastic_normal - e.start.elastic_tangential;
  std::printf("[measured] driven cell, %ld steps, %zu grains: drive work %.4f, damping %.4f, sliding %.4f, "
              "stiffness %+.4f, d kinetic %+.4f, d gravity %+.4f, d elastic %+.4f, residual %+.3e (%.2e of the work)\n",
              e.steps, sim.particles().n_mobile(), e.drive_work, e.damping, e.sliding, e.stiffness, kinetic,
              e.now.gravity - e.start.gravity, elastic, e.residual(), e.residual() / e.drive_work);
  EXPECT_EQ(e.steps, 999999);
  EXPECT_GT(e.drive_work, 0.0);
  EXPECT_GT(e.damping, 0.0);
  EXPECT_GT(e.sliding, 0.0);
  EXPECT_LE(std::abs(e.residual()), 0.01 * e.drive_work);
}

TEST(EnergyBudget, ResidualIsFirstOrderInDtFromTheHalfStepVelocities) {
  // Why the driven budget closes to O(dt) and not O(dt^2): the dashpot and the Coulomb slip are evaluated
  // with the half-step velocities v(t - dt/2) (velocity Verlet as in LAMMPS), a lag of dt/2 in every
  // velocity-dependent force. The residual over the same 5 tau from the same settled pack must then halve
  // with dt: the ratio 2 within [1.5, 2.7] (a second-order residual would give 4).
  const scene::CellConfig c = small_cell();
  const Simulation settled = scene::build_cell(c);
  auto residual = [&](double dt) {
    SimulationParams sp = settled.params();
    sp.dt = dt;
    Simulation sim(ParticleStore(settled.particles()), sp);
    sim.start_drive(c.omega);
    sim.enable_energy_budget();
    sim.run(std::lround(5.0 / dt));
    return sim.energy_budget()->residual() / sim.energy_budget()->drive_work;
  };
  const double coarse = residual(1e-4), fine = residual(5e-5);
  std::printf("[measured] driven cell, 5 tau: residual / drive work %.3e at dt = 1e-4, %.3e at 5e-5 (ratio %.2f)\n",
              coarse, fine, coarse / fine);
  EXPECT_GT(coarse / fine, 1.5);
  EXPECT_LT(coarse / fine, 2.7);
}

TEST(EnergyBudget, KeepingItChangesNoBit) {
  // The budget runs the one-contact force path; its forces must be the batched path's, bit for bit.
  const scene::CellConfig c = small_cell();
  Simulation with = scene::build_cell(c);
  Simulation without(with.capture(), with.params());
  for (Simulation* s : {&with, &without}) s->start_drive(c.omega);
  with.enable_energy_budget();
  with.run(20000);
  without.run(20000);
  EXPECT_TRUE(test::same_bits(with.particles().x, without.particles().x));
  EXPECT_TRUE(test::same_bits(with.particles().w, without.particles().w));
  EXPECT_TRUE(test::same_bits(with.neighbors().shear(), without.neighbors().shear()));
}

// Largest |E(t) - E(0)| over 2 tau of an undamped, frictionless gas of 120 grains bouncing in a cylinder
// with a floor, under gravity (no drive: the residual is minus the drift of the total energy).
double energy_drift(double dt) {
  ParticleStore p;
  Rng rng(11);
  scene::InsertionParams ins;
  ins.container_radius = 3.0;
  ins.z_min = 0.6;
  ins.count = 120;
  scene::insert_grains(p, ins, rng, 0);
  for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
  SimulationParams sp;
  sp.dt = dt;
  sp.contact.gamma_n = 0.0;
  sp.contact.mu = sp.contact.mu_wall = 0.0;
  sp.walls.cylinder = walls::CylinderWall{3.0};
  sp.walls.floor = walls::PlaneWall{0.0};
  Simulation sim(std::move(p), sp);
  sim.enable_energy_budget();
  const long steps = std::lround(2.0 / dt), every = std::lround(0.01 / dt);
  double worst = 0.0;
  for (long k = 0; k < steps; k += every) {
    sim.run(every);
    worst = std::max(worst, std::abs(sim.energy_budget()->residual()));
  }
  if (dt == 1e-4)
    std::printf("[measured] gas: %zu grains, %ld steps, %ld contacts at the end\n", sim.particles().size(),
                sim.step(), sim.last_contacts().contacts);
  return worst / sim.energy_budget()->start.total();
}

TEST(EnergyBudget, ConservativeDriftIsSecondOrderInDt) {
  // Velocity Verlet's energy error is O(dt^2) (its shadow Hamiltonian; Hairer, Lubich & Wanner,
  // Geometric Numerical Integration, Ch. IX): halving dt divides the largest drift by 4. The Hertz force
  // ~ delta^{3/2} is not smooth at contact onset, which adds a higher-order term; the bounds [3, 5.3]
  // accept an observed order between 1.6 and 2.4 (a first-order scheme gives a ratio of 2).
  const double d4 = energy_drift(4e-4), d2 = energy_drift(2e-4), d1 = energy_drift(1e-4);
  std::printf("[measured] undamped frictionless drift / E: dt 4e-4 %.3e, 2e-4 %.3e, 1e-4 %.3e; ratios %.2f %.2f "
              "(order %.2f %.2f)\n",
              d4, d2, d1, d4 / d2, d2 / d1, std::log2(d4 / d2), std::log2(d2 / d1));
  EXPECT_GT(d4 / d2, 3.0);
  EXPECT_LT(d4 / d2, 5.3);
  EXPECT_GT(d2 / d1, 3.0);
  EXPECT_LT(d2 / d1, 5.3);
  EXPECT_LT(d1, 1e-4);
}

}  // namespace
}  // namespace dem
