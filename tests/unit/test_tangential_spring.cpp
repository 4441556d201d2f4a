// The tangential law in isolation (contact/tangential_law.hpp), then its history inside a simulation
// across neighbour-list rebuilds and grain reordering.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "contact/contact_law.hpp"
#include "core/rng.hpp"
#include "scene/insertion.hpp"
#include "support/assert_close.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

using Law = contact::ContactLaw<contact::HertzNormal, contact::ViscousNormalDamping, contact::CoulombSpring<false>>;

Law paper_law() {
  const contact::ContactParams c;
  return Law{{c.k_n}, {c.gamma_n}, {c.k_t, 0.0, c.mu}};
}

contact::PairKinematics<double> resting_contact(double overlap, Vec3 v_t) {
  return {{0, 0, 1}, overlap, overlap / 1.0, 0.5, 0.0, v_t};  // d = 1
}

TEST(TangentialSpring, BelowCoulombLimitIsLinearInAccumulatedDisplacement) {
  // F_t = -sqrt(delta/d) k_t sum(v_t dt) exactly while |F_t| < mu |F_n|.
  const Law law = paper_law();
  const double overlap = 1e-3, dt = 1e-4;
  const Vec3 v_t{1e-3, 2e-3, 0};
  Vec3 shear{};
  contact::ContactForce<double> f{};
  const int steps = 50;
  for (int k = 0; k < steps; ++k) f = law.evaluate(resting_contact(overlap, v_t), shear, dt);
  const double scale = std::sqrt(overlap);
  const Vec3 expected = -scale * law.tangential.k_t * (steps * dt) * v_t;
  const double fn = scale * law.normal.k_n * overlap;
  ASSERT_LT(norm(expected), 0.5 * law.tangential.mu * fn);  // the setup really is below the limit
  EXPECT_CLOSE_REL(f.tangential.x, expected.x, 1e-12);      // round-off only
  EXPECT_CLOSE_REL(f.tangential.y, expected.y, 1e-12);
  EXPECT_DOUBLE_EQ(f.tangential.z, 0.0);
  EXPECT_CLOSE_REL(f.force.z, fn, 1e-12);
}

TEST(TangentialSpring, CoulombCapHoldsAndHistoryIsElasticPart) {
  const Law law = paper_law();
  const double overlap = 1e-3;
  Vec3 shear{};
  const Vec3 v_t{1.0, 0, 0};
  contact::ContactForce<double> f{};
  for (int k = 0; k < 100; ++k) f = law.evaluate(resting_contact(overlap, v_t), shear, 1e-4);
  const double fn = std::sqrt(overlap) * law.normal.k_n * overlap;
  EXPECT_CLOSE_REL(norm(f.tangential), law.tangential.mu * fn, 1e-12);
  EXPECT_LT(f.tangential.x, 0.0);  // opposes the sliding
  // The stored displacement is exactly what the capped force implies: F_t = -sqrt(delta) k_t s.
  EXPECT_CLOSE_REL(-std::sqrt(overlap) * law.tangential.k_t * shear.x, f.tangential.x, 1e-12);
}

// The law without history (contact.tangential = "viscous"): F_t = -sqrt(delta/d) gamma_t m_eff v_t below
// the Coulomb cap, mu |F_n| along -v_t above it; the same at every call (nothing accumulates) and the
// history argument is left alone.
TEST(ViscousFriction, IsADashpotOnTheSlipVelocityCappedAtCoulomb) {
  using Viscous = contact::ContactLaw<contact::HertzNormal, contact::ViscousNormalDamping, contact::ViscousFriction>;
  static_assert(!Viscous::has_history, "no per-contact state");
  const contact::ContactParams c;
  const double gamma_t = 25.0, overlap = 1e-3;
  const Viscous law{{c.k_n}, {c.gamma_n}, {c.k_t, gamma_t, c.mu}};
  const double scale = std::sqrt(overlap), fn = scale * c.k_n * overlap;
  Vec3 shear{7, 8, 9};
  const Vec3 slow{1e-3, -2e-3, 0};
  contact::ContactForce<double> f{};
  for (int k = 0; k < 3; ++k) f = law.evaluate(resting_contact(overlap, slow), shear, 1e-4);
  const Vec3 expected = -scale * gamma_t * 0.5 * slow;  // m_eff = 0.5
  ASSERT_LT(norm(expected), 0.5 * c.mu * fn);
  EXPECT_CLOSE_REL(f.tangential.x, expected.x, 1e-12);
  EXPECT_CLOSE_REL(f.tangential.y, expected.y, 1e-12);
  EXPECT_EQ(shear.x, 7.0);
  const Vec3 fast{10.0, 0, 0};
  f = law.evaluate(resting_contact(overlap, fast), shear, 1e-4);
  EXPECT_CLOSE_REL(norm(f.tangential), c.mu * fn, 1e-12);
  EXPECT_LT(f.tangential.x, 0.0);
  // At rest it carries nothing: no static friction without a spring.
  f = law.evaluate(resting_contact(overlap, {}), shear, 1e-4);
  EXPECT_EQ(norm(f.tangential), 0.0);
}

TEST(TangentialSpring, HistoryFollowsTheTurningContactPlaneAndKeepsItsLength) {
  // Rotate the normal by 30 degrees about y with no new tangential motion: the displacement is
  // brought back into the new tangent plane with its length unchanged (Luding 2008).
  const Law law = paper_law();
  Vec3 shear{2e-4, 0, 0};
  const double a = std::numbers::pi / 6;
  contact::PairKinematics k = resting_contact(1e-3, {});
  k.n = {std::sin(a), 0, std::cos(a)};
  law.evaluate(k, shear, 1e-4);
  EXPECT_NEAR(dot(shear, k.n), 0.0, 1e-18);
  EXPECT_CLOSE_REL(norm(shear), 2e-4, 1e-12);
}

// A settled pack of ~100 grains in a small frictional cylinder, then tipped (gravity tilted by 17 deg):
// many contacts hold static friction, so their histories carry real load.
ParticleStore settled_pack() {
  ParticleStore p;
  Rng rng(7);
  scene::InsertionParams ins;
  ins.container_radius = 3.0;
  ins.z_min = 0.55;
  ins.count = 100;
  ins.polydispersity = 0.1;
  scene::insert_grains(p, ins, rng, 0);
  SimulationParams sp;
  sp.walls.cylinder = walls::CylinderWall{3.0};
  sp.walls.floor = walls::PlaneWall{0.0};
  Simulation sim(std::move(p), sp);
  sim.run(30000);
  return sim.particles();
}

SimulationParams tipped(double skin, int sort_every) {
  SimulationParams sp;
  sp.walls.cylinder = walls::CylinderWall{3.0};
  sp.walls.floor = walls::PlaneWall{0.0};
  sp.gravity = {0.3, 0.0, -1.0};
  sp.skin = skin;
  sp.sort_every_rebuilds = sort_every;
  return sp;
}

// Positions after `steps`, indexed by grain id.
std::vector<Vec3> positions_by_id(const Simulation& sim) {
  std::vector<Vec3> out(sim.particles().size());
  for (std::size_t i = 0; i < out.size(); ++i) out[sim.particles().id[i]] = sim.particles().x[i];
  return out;
}

// Largest distance between the same grain (by id) in two runs.
double largest_difference(const Simulation& x, const Simulation& y) {
  const auto a = positions_by_id(x), b = positions_by_id(y);
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, norm(a[k] - b[k]));
  return worst;
}

TEST(TangentialSpring, HistorySurvivesRebuildsAndReordering) {
  // Reference: a skin so wide the list is never rebuilt. Test: a skin of 1e-6 d rebuilds the list
  // every few steps and re-sorts the grains at every rebuild, which changes the summation order, so
  // the runs may differ by round-off (1e-9 d allows for its growth over 5,000 steps). Had the history
  // been lost at a rebuild, the static friction there would vanish: see the next test for the size.
  const ParticleStore start = settled_pack();
  Simulation ref(start, tipped(0.5, 0));
  Simulation test(start, tipped(1e-6, 1));
  ref.run(5000);
  test.run(2500);
  // Midway, shuffle the grains in memory (as a migration or restart would) and carry on.
  std::vector<std::uint32_t> order(test.particles().size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(order.size() - 1 - k);
  test.reorder(order);
  test.run(2500);
  EXPECT_LT(ref.neighbor_builds(), 20);
  EXPECT_GT(test.neighbor_builds(), 1000);
  const double worst = largest_difference(ref, test);
  std::printf("[measured] %ld rebuilds vs %ld; largest position difference %.3g d\n", test.neighbor_builds(),
              ref.neighbor_builds(), worst);
  EXPECT_LT(worst, 1e-9);
}

TEST(TangentialSpring, ReplacingTheGrainSetKeepsHistories) {
  // reset_particles (used to trim a pack) keeps the pair histories of the grains that remain. It
  // re-primes forces with the full-step velocities, a perturbation of ~1e-6 d over 2,500 steps here;
  // losing the histories instead moves grains by ~1e-1 d (next test), so 1e-4 d separates the two.
  const ParticleStore start = settled_pack();
  Simulation ref(start, tipped(0.5, 0));
  Simulation reset(start, tipped(0.5, 0));
  ref.run(5000);
  reset.run(2500);
  reset.reset_particles(reset.particles());
  reset.run(2500);
  const double worst = largest_difference(ref, reset);
  std::printf("[measured] reset_particles midway: largest position difference %.3g d\n", worst);
  EXPECT_LT(worst, 1e-4);
}

TEST(TangentialSpring, ReorderRejectsOrdersThatAreNotPermutationsOrMoveFrozenGrains) {
  ParticleStore p;
  p.add({0, 0, 0}, {}, 1.0, Family::frozen_static, 0);
  p.add({2, 0, 0}, {}, 1.0, Family::mobile, 1);
  p.add({4, 0, 0}, {}, 1.0, Family::mobile, 2);
  Simulation sim(std::move(p), test::free_space(1e-4));
  EXPECT_THROW(sim.reorder({0, 1}), std::invalid_argument);
  EXPECT_THROW(sim.reorder({0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(sim.reorder({1, 0, 2}), std::invalid_argument);
  EXPECT_NO_THROW(sim.reorder({0, 2, 1}));
}

TEST(TangentialSpring, LosingHistoryWouldBeDetected) {
  // Dropping all pair histories once, midway, must move grains by far more than the 1e-9 d above.
  const ParticleStore start = settled_pack();
  Simulation ref(start, tipped(0.5, 0));
  Simulation lossy(start, tipped(0.5, 0));
  ref.run(5000);
  lossy.run(2500);
  lossy.clear_contact_history();  // what a rebuild that lost the histories would do
  lossy.run(2500);
  const double worst = largest_difference(ref, lossy);
  std::printf("[measured] history dropped once: largest position difference %.3g d\n", worst);
  EXPECT_GT(worst, 1e-7);
}

}  // namespace
}  // namespace dem
