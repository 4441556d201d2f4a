// The domain decomposition under mpirun -n 1, 2, 3, 4 (CTest label mpi). Every process runs every
// case. Collectives come first and the assertions after, on data every process holds, so that a
// failing expectation cannot leave one process waiting for the others.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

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
  const ParticleStore& s = serial.particles();
  ASSERT_EQ(s.size(), uninterrupted.size());
  EXPECT_LT(max_difference(s.x, uninterrupted.x, s, uninterrupted), 1e-10);
  EXPECT_EQ(k.particles.size(), uninterrupted.size());
  EXPECT_EQ(k.particles.n_ghost, 0u);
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
