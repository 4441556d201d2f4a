// The domain decomposition under mpirun -n 1, 2, 3, 4 (CTest label mpi). Every process runs every
// case. Collectives come first and the assertions after, on data every process holds, so that a
// failing expectation cannot leave one process waiting for the others.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "mpi/mpi_session.hpp"
#include "scene/bottom_layer.hpp"
#include "scene/insertion.hpp"
#include "sim/simulation.hpp"
#include "support/same_store.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

Domain* g_domain = nullptr;

// The values the tests measure, printed once (by the first process) as in the other physics tests.
template <class... Args>
void measured(const char* format, Args... args) {
  if (g_domain->rank() != 0) return;
  std::printf("[measured] %d processes: ", g_domain->ranks());
  std::printf(format, args...);
  std::printf("\n");
}

// A small split-bottom cell, settled for a while so that grains touch (friction histories, the rotating
// disk, the wall and grains on the axis and on the cut planes all take part): ~450 grains.
SimulationParams cell_params() {
  SimulationParams s;
  s.dt = 2.0e-4;
  s.walls.cylinder = walls::CylinderWall{5.2};
  s.walls.floor = walls::PlaneWall{-1.0};
  return s;
}

Simulation settled_cell() {
  static const SimulationState state = [] {
    Rng rng(7);
    ParticleStore p;
    const std::size_t n_bottom = scene::add_ring_bottom(p, {4.0, 5.2, 1.0, -0.5}, rng, 0);
    scene::InsertionParams ins{5.2, 0.6, 360};
    ins.polydispersity = 0.1;
    scene::insert_grains(p, ins, rng, static_cast<std::uint32_t>(n_bottom));
    Simulation sim(std::move(p), cell_params());
    sim.run(6000);  // serial, the same on every process
    sim.start_drive(0.5);
    sim.run(500);
    return sim.capture();
  }();
  return Simulation(state, cell_params());
}

std::map<std::uint32_t, std::size_t> index_by_id(const ParticleStore& p) {
  std::map<std::uint32_t, std::size_t> m;
  for (std::size_t i = 0; i < p.size(); ++i) m[p.id[i]] = i;
  return m;
}

double max_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                      const ParticleStore& pa, const ParticleStore& pb) {
  const auto ib = index_by_id(pb);
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, norm(a[i] - b[ib.at(pa.id[i])]));
  return worst;
}

// Shared among the processes, the cell follows the serial trajectory to round-off: the only difference
// is the order in which a grain's contact forces are summed (tolerance: 1e-10 d after 1,000 steps;
// round-off of 1e-16 grows by orders of magnitude in a sheared pack, not by 10^6).
TEST(Domain, SharedRunFollowsTheSerialTrajectory) {
  Simulation serial = settled_cell();
  Simulation shared = settled_cell();
  shared.distribute(*g_domain);
  serial.run(1000);
  shared.run(1000);
  const ParticleStore all = shared.collect();
  const ParticleStore& ref = serial.particles();
  ASSERT_EQ(all.size(), ref.size());
  ASSERT_EQ(all.n_frozen, ref.n_frozen);
  EXPECT_EQ(shared.total_grains(), ref.size());
  EXPECT_LT(max_difference(all.x, ref.x, all, ref), 1e-10);
  EXPECT_LT(max_difference(all.v, ref.v, all, ref), 1e-8);
  EXPECT_LT(max_difference(all.w, ref.w, all, ref), 1e-7);
  measured("after 1000 steps max |dx| = %.2g d, |dv| = %.2g d/tau against the serial run (%zu grains, %zu ghosts here)",
           max_difference(all.x, ref.x, all, ref), max_difference(all.v, ref.v, all, ref), all.size(), shared.particles().n_ghost);
  EXPECT_EQ(serial.step(), shared.step());
}

// The same number of processes gives the same bits.
TEST(Domain, SameProcessCountGivesIdenticalBits) {
  Simulation a = settled_cell(), b = settled_cell();
  a.distribute(*g_domain);
  b.distribute(*g_domain);
  a.run(600);
  b.run(600);
  const ParticleStore pa = a.collect(), pb = b.collect();
  test::expect_same_store(pa, pb);
}

// Free grains with random velocities and no external force: total momentum is conserved to round-off
// while grains cross subdomains (each contact adds equal and opposite forces), and none is lost or
// doubled.
TEST(Domain, MigrationConservesGrainsAndMomentum) {
  Rng rng(11);
  ParticleStore p;
  scene::InsertionParams ins{6.0, 0.0, 400};
  ins.speed = 2.0;
  ins.spacing_factor = 1.02;
  scene::insert_grains(p, ins, rng, 0);
  SimulationParams params = test::free_space(1.0e-4);
  Simulation sim(std::move(p), params);
  auto momentum = [](const ParticleStore& s) {
    Vec3 m{};
    for (std::size_t i = 0; i < s.size(); ++i) m += s.mass[i] * s.v[i];
    return m;
  };
  double scale = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) scale += sim.particles().mass[i] * norm(sim.particles().v[i]);
  const Vec3 before = momentum(sim.particles());
  sim.distribute(*g_domain);
  std::set<std::uint32_t> mine_before(sim.particles().id.begin(), sim.particles().id.begin() + static_cast<long>(sim.particles().n_local()));
  const long builds_before = sim.neighbor_builds();
  sim.run(3000);
  std::size_t arrived = 0;
  for (std::size_t i = 0; i < sim.particles().n_local(); ++i) arrived += mine_before.count(sim.particles().id[i]) ? 0 : 1;
  const double arrived_all = g_domain->sum(static_cast<double>(arrived));
  const ParticleStore all = sim.collect();
  EXPECT_EQ(all.size(), 400u);
  std::set<std::uint32_t> ids(all.id.begin(), all.id.end());
  EXPECT_EQ(ids.size(), 400u);
  EXPECT_LT(norm(momentum(all) - before), 1e-12 * scale);
  measured("momentum change %.2g of sum m|v|, %.0f grains changed subdomain, %ld list builds", norm(momentum(all) - before) / scale,
           arrived_all, sim.neighbor_builds() - builds_before);
  EXPECT_GT(sim.neighbor_builds(), builds_before);
  if (g_domain->ranks() > 1) {
    EXPECT_GT(arrived_all, 0.0) << "no grain changed subdomain: the test shows nothing";
  }
}

// A capture holds all grains whatever the number of processes. Continued with the same number it is
// the uninterrupted run to the bit; continued serially, the same trajectory to round-off.
TEST(Domain, CaptureRestartsWithAnyProcessCount) {
  Simulation run = settled_cell();
  run.distribute(*g_domain);
  run.run(300);
  run.realign();
  const SimulationState k = run.capture();
  run.run(400);
  const ParticleStore uninterrupted = run.collect();

  Simulation again(k, cell_params());
  again.distribute(*g_domain);
  again.run(400);
  const ParticleStore resumed = again.collect();

  Simulation serial(k, cell_params());
  serial.run(400);

  test::expect_same_store(resumed, uninterrupted);
  EXPECT_EQ(again.neighbor_builds(), run.neighbor_builds());
  const ParticleStore& s = serial.particles();
  ASSERT_EQ(s.size(), uninterrupted.size());
  EXPECT_LT(max_difference(s.x, uninterrupted.x, s, uninterrupted), 1e-10);
  measured("resumed serially from the capture: max |dx| = %.2g d after 400 steps", max_difference(s.x, uninterrupted.x, s, uninterrupted));
  EXPECT_EQ(k.particles.size(), uninterrupted.size());
  EXPECT_EQ(k.particles.n_ghost, 0u);
}

// Both processes that hold a pair across a cut keep its tangential history, and they agree to the bit
// (the pair is oriented by id on both, so both evaluate it with the same operands).
TEST(Domain, CopiesOfASharedPairsHistoryAgree) {
  Simulation sim = settled_cell();
  sim.distribute(*g_domain);
  double mismatches = 0.0, shared = 0.0;
  for (int round = 0; round < 4; ++round) {
    sim.run(150);
    const auto mine = sim.neighbors().harvest_history(sim.particles());
    const auto all = g_domain->gather(mine);  // one entry per pair
    std::map<std::uint64_t, Vec3> first;
    for (const auto& e : all) first[e.key] = e.shear;
    const auto& p = sim.particles();
    std::set<std::uint32_t> ghost(p.id.begin() + static_cast<long>(p.n_local()), p.id.end());
    double mm = 0.0, sh = 0.0;
    for (const auto& e : mine) {
      const bool crosses = ghost.count(static_cast<std::uint32_t>(e.key >> 32)) || ghost.count(static_cast<std::uint32_t>(e.key & 0xffffffffu));
      sh += crosses ? 1.0 : 0.0;
      mm += std::memcmp(&first.at(e.key), &e.shear, sizeof(Vec3)) != 0 ? 1.0 : 0.0;
    }
    mismatches += g_domain->sum(mm);
    shared += g_domain->sum(sh);
  }
  if (g_domain->ranks() > 1) {
    EXPECT_GT(shared, 0.0) << "no pair across a cut: the test shows nothing";
  }
  EXPECT_EQ(mismatches, 0.0) << "of " << shared << " shared history entries";
  measured("%.0f of %.0f copies of shared pair histories differ", mismatches, shared);
}

// Fewer grains than processes: some own nothing at the start, and grains cross into empty subdomains
// while two of them collide across a cut; the serial trajectory to round-off.
TEST(Domain, ProcessesWithoutGrains) {
  auto make = [] {
    ParticleStore p;
    p.add({-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, 1.0, Family::mobile, 0);
    p.add({1.0, 0.05, 0.0}, {-1.0, 0.0, 0.0}, 1.0, Family::mobile, 1);
    p.add({0.0, 3.0, 0.2}, {0.0, -1.0, 0.0}, 0.9, Family::mobile, 2);
    return Simulation(std::move(p), test::free_space(1.0e-4));
  };
  Simulation serial = make(), shared = make();
  shared.distribute(*g_domain);
  const double empty = g_domain->sum(shared.particles().n_local() == 0 ? 1.0 : 0.0);
  serial.run(12000);
  shared.run(12000);
  const ParticleStore all = shared.collect();
  const ParticleStore& ref = serial.particles();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_LT(max_difference(all.x, ref.x, all, ref), 1e-10);
  EXPECT_LT(max_difference(all.v, ref.v, all, ref), 1e-8);
  EXPECT_GT(std::abs(ref.v[0].y) + std::abs(ref.v[1].y), 1e-3) << "no collision";
  if (g_domain->ranks() > 3) {
    EXPECT_GT(empty, 0.0);
  }
}

// A grain going unstable on one process stops every process at the same step with that grain's
// diagnosis (none is left waiting in a collective).
TEST(Domain, AnInstabilityOnOneProcessStopsThemAll) {
  Simulation sim = settled_cell();
  const auto victim = static_cast<std::uint32_t>(sim.particles().n_frozen + 40);  // a mobile grain (ids: bottom first)
  sim.distribute(*g_domain);
  const ParticleStore& p = sim.particles();
  for (std::size_t i = p.n_frozen; i < p.n_local(); ++i)
    if (p.id[i] == victim) sim.mutable_particles().v[i] = {0.0, 0.0, 50.0};  // above the 20 d/tau limit
  std::string message;
  try {
    sim.run(50);
  } catch (const StabilityError& e) {
    message = e.what();
  }
  const double stopped = g_domain->sum(message.empty() ? 0.0 : 1.0);
  const double same = g_domain->sum(g_domain->first_failure(message) == message ? 1.0 : 0.0);
  EXPECT_EQ(stopped, g_domain->ranks());
  EXPECT_EQ(same, g_domain->ranks());
  EXPECT_NE(message.find("grain id " + std::to_string(victim)), std::string::npos) << message;
  EXPECT_NE(message.find("exceeds the limit"), std::string::npos) << message;
}

// Sums over the processes give the serial values.
TEST(Domain, KineticEnergyAndGrainCountAreGlobal) {
  Simulation serial = settled_cell();
  Simulation shared = settled_cell();
  shared.distribute(*g_domain);
  const double ke_serial = serial.kinetic_energy_per_mobile();
  const double ke_shared = shared.kinetic_energy_per_mobile();
  EXPECT_NEAR(ke_shared, ke_serial, 1e-12 * ke_serial);
  EXPECT_EQ(shared.total_grains(), serial.total_grains());
  EXPECT_EQ(shared.collect().n_mobile(), serial.particles().n_mobile());
}

}  // namespace
}  // namespace dem

int main(int argc, char** argv) {
  dem::mpi::Session session(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  // An exception ends the process (and mpirun the job) instead of leaving the others in a collective.
  GTEST_FLAG_SET(catch_exceptions, false);
  if (!session.domain()) {
    std::fprintf(stderr, "run under mpirun: the domain decomposition needs an MPI launcher\n");
    return 2;
  }
  dem::g_domain = session.domain();
  // Only the first process prints the report; all take part.
  if (session.rank() != 0) delete ::testing::UnitTest::GetInstance()->listeners().Release(
      ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  return RUN_ALL_TESTS();
}
