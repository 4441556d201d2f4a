// Restitution with the paper's damping (gamma_n = 50) against an independent integration of the 1-D
// contact ODE of Silbert et al. (2001), Eq. (1), for the overlap delta(t):
//   m_eff delta'' = -sqrt(delta/d) (k_n delta + gamma_n m_eff delta'),  delta(0) = 0, delta'(0) = v0,
// integrated with classical RK4 at 1e5 steps per contact (error ~1e-12, far below the tolerance);
// e = -delta'(t_end) / v0 at the exit delta = 0. The engine runs at the paper's dt = 1e-4, and must
// agree within 0.5% (the tolerance).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/assert_close.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

double reference_restitution(double v0, double m_eff, double d, double k_n, double gamma_n) {
  auto accel = [&](double x, double u) {
    const double s = x > 0 ? std::sqrt(x / d) : 0.0;
    return -s * (k_n * x + gamma_n * m_eff * u) / m_eff;
  };
  const double h = 1e-8;
  double x = 0.0, u = v0;
  for (long k = 0; k < 100000000; ++k) {
    const double k1x = u, k1u = accel(x, u);
    const double k2x = u + 0.5 * h * k1u, k2u = accel(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
    const double k3x = u + 0.5 * h * k2u, k3u = accel(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
    const double k4x = u + h * k3u, k4u = accel(x + h * k3x, u + h * k3u);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double un = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (k > 0 && xn <= 0.0) {
      const double f = x / (x - xn);  // linear interpolation to delta = 0
      return -(u + f * (un - u)) / v0;
    }
    x = xn;
    u = un;
  }
  return NAN;
}

// Relative normal speed after a head-on grain-grain collision, divided by the speed before.
double engine_pair_restitution(double v0, double dt) {
  ParticleStore p;
  p.add({-0.5005, 0, 0}, {v0 / 2, 0, 0}, 1.0, Family::mobile, 0);
  p.add({0.5005, 0, 0}, {-v0 / 2, 0, 0}, 1.0, Family::mobile, 1);
  SimulationParams sp = test::free_space(dt);
  sp.contact = test::frictionless(50.0);
  Simulation sim(std::move(p), sp);
  sim.run(static_cast<long>(0.2 / dt));  // contact lasts ~0.02 tau
  const auto& q = sim.particles();
  const std::size_t i0 = q.id[0] == 0 ? 0 : 1, i1 = 1 - i0;  // find the grains by id, not index
  EXPECT_GT(norm(q.x[i1] - q.x[i0]), 1.0);  // separated
  return (q.v[i1].x - q.v[i0].x) / v0;
}

// A grain thrown at a frozen bottom grain: frozen grains are infinitely heavy, so m_eff = m as for a
// wall, while d in sqrt(delta/d) is the pair's mean diameter.
double engine_frozen_restitution(double v0, double dt) {
  ParticleStore p;
  p.add({0.5005, 0, 0}, {}, 1.0, Family::frozen_static, 0);
  p.add({-0.5005, 0, 0}, {v0, 0, 0}, 1.0, Family::mobile, 1);
  SimulationParams sp = test::free_space(dt);
  sp.contact = test::frictionless(50.0);
  Simulation sim(std::move(p), sp);
  sim.run(static_cast<long>(0.2 / dt));
  return -sim.particles().v[1].x / v0;
}

// A grain thrown radially at the cylinder wall (the wall law: m_eff = m_i, d = d_i), starting `gap` from
// it. Starting several skins away, the grain is not among the wall's candidates when the run starts
// and must become one at a list rebuild on its way.
double engine_wall_restitution(double v0, double dt, double gap = 1e-3) {
  ParticleStore p;
  const double radius = 5.0;
  p.add({radius - 0.5 - gap, 0, 0}, {v0, 0, 0}, 1.0, Family::mobile, 0);
  SimulationParams sp = test::free_space(dt);
  sp.contact = test::frictionless(50.0);
  sp.walls.cylinder = walls::CylinderWall{radius};
  Simulation sim(std::move(p), sp);
  sim.run(static_cast<long>((0.2 + gap / v0) / dt));
  EXPECT_LT(sim.particles().x[0].x, radius - 0.5);  // it came back
  return -sim.particles().v[0].x / v0;
}

// The same against the floor, thrown down from `gap` above it.
double engine_floor_restitution(double v0, double dt, double gap) {
  ParticleStore p;
  p.add({0, 0, 0.5 + gap}, {0, 0, -v0}, 1.0, Family::mobile, 0);
  SimulationParams sp = test::free_space(dt);
  sp.contact = test::frictionless(50.0);
  sp.walls.floor = walls::PlaneWall{0.0};
  Simulation sim(std::move(p), sp);
  sim.run(static_cast<long>((0.2 + gap / v0) / dt));
  EXPECT_GT(sim.particles().x[0].z, 0.5);
  return sim.particles().v[0].z / v0;
}

TEST(Restitution, GrainPairMatchesIndependentOdeIntegration) {
  const contact::ContactParams c;
  for (double v0 : {0.3, 1.0, 2.0}) {
    const double expected = reference_restitution(v0, 0.5, 1.0, c.k_n, 50.0);
    const double measured = engine_pair_restitution(v0, 1e-4);
    test::report(("pair restitution, v0=" + std::to_string(v0)).c_str(), measured, expected);
    EXPECT_CLOSE_REL(measured, expected, 0.005);
    EXPECT_LT(measured, 1.0);
  }
}

TEST(Restitution, GrainOnFrozenGrainUsesTheMobileMass) {
  const contact::ContactParams c;
  for (double v0 : {0.1, 1.0}) {
    const double expected = reference_restitution(v0, 1.0, 1.0, c.k_n, 50.0);
    const double measured = engine_frozen_restitution(v0, 1e-4);
    test::report(("frozen-grain restitution, v0=" + std::to_string(v0)).c_str(), measured, expected);
    EXPECT_CLOSE_REL(measured, expected, 0.005);
    // ...and not the pair value (m_eff = m/2), which differs by far more than the tolerance.
    EXPECT_GT(std::fabs(measured - reference_restitution(v0, 0.5, 1.0, c.k_n, 50.0)), 0.005);
  }
}

TEST(Restitution, GrainOnWallMatchesIndependentOdeIntegration) {
  const contact::ContactParams c;
  for (double v0 : {0.3, 1.0, 2.0}) {
    const double expected = reference_restitution(v0, 1.0, 1.0, c.k_n, 50.0);
    const double measured = engine_wall_restitution(v0, 1e-4);
    test::report(("wall restitution, v0=" + std::to_string(v0)).c_str(), measured, expected);
    EXPECT_CLOSE_REL(measured, expected, 0.005);
  }
}

// The force loop evaluates a wall only for the grains that may touch it before the next list build
// (sim/force_field_impl.hpp): a grain thrown from 3 d (15 skins) away must still bounce as from nearby.
TEST(Restitution, GrainThrownFromAfarBouncesOffWallAndFloorAlike) {
  const contact::ContactParams c;
  for (double v0 : {0.3, 2.0}) {
    const double expected = reference_restitution(v0, 1.0, 1.0, c.k_n, 50.0);
    EXPECT_CLOSE_REL(engine_wall_restitution(v0, 1e-4, 3.0), expected, 0.005);
    EXPECT_CLOSE_REL(engine_floor_restitution(v0, 1e-4, 3.0), expected, 0.005);
  }
}

}  // namespace
}  // namespace dem
