// The guard's basic stops and two stiff-contact invariants. The scene-level hard cases (the split, fast
// drives, extreme laws, NaN mid-run with checkpoints) are in experiments/hard/ (ctest -L hard).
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

}  // namespace
}  // namespace dem
