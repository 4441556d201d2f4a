// Head-on collision of two equal Hertzian spheres without damping or friction, against Hertz's
// closed forms (e.g. Johnson, Contact Mechanics (1985), Sec. 11.4). With F = K delta^{3/2},
// K = k_n / sqrt(d) (Silbert et al. 2001 with gamma_n = 0) and relative speed v0:
//   delta_max = (5 m_eff v0^2 / (4 K))^{2/5}
//   t_c = 2 (delta_max / v0) I,  I = int_0^1 dx / sqrt(1 - x^{5/2}) = Gamma(2/5) Gamma(1/2) / (5/2 Gamma(9/10)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "support/assert_close.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

struct CollisionRecord {
  double duration = 0.0, max_overlap = 0.0, ke_before = 0.0, ke_after = 0.0, v_rel_after = 0.0;
};

// Grains of diameters d1 and d2 approach head-on at relative speed v0 (centre of mass at rest).
CollisionRecord collide(double v0, double dt, double gamma_n, double d1 = 1.0, double d2 = 1.0,
                        const std::string& law = "hertz") {
  ParticleStore p;
  const double gap = 1e-3, m1 = grain_mass(d1), m2 = grain_mass(d2);
  const double reach = 0.5 * (d1 + d2);
  p.add({-(reach + gap) / 2, 0, 0}, {v0 * m2 / (m1 + m2), 0, 0}, d1, Family::mobile, 0);
  p.add({(reach + gap) / 2, 0, 0}, {-v0 * m1 / (m1 + m2), 0, 0}, d2, Family::mobile, 1);
  const double diameter = reach;
  SimulationParams sp = test::free_space(dt);
  sp.contact = test::frictionless(gamma_n);
  sp.contact.normal_law = law;
  Simulation sim(std::move(p), sp);
  auto ke = [&] {
    const auto& q = sim.particles();
    return 0.5 * q.mass[0] * norm2(q.v[0]) + 0.5 * q.mass[1] * norm2(q.v[1]);
  };
  CollisionRecord r;
  r.ke_before = ke();
  // Entry and exit times are interpolated linearly between the steps that straddle zero overlap.
  double t_enter = -1.0, t_exit = -1.0, prev = gap * -1.0;
  for (long k = 0; k < static_cast<long>(1.0 / dt) && t_exit < 0.0; ++k) {
    sim.run(1);
    const auto& q = sim.particles();
    const double overlap = diameter - norm(q.x[1] - q.x[0]);
    const double t_prev = sim.time() - dt;
    if (t_enter < 0.0 && overlap > 0.0) t_enter = t_prev + dt * (-prev) / (overlap - prev);
    if (t_enter >= 0.0 && overlap <= 0.0) t_exit = t_prev + dt * prev / (prev - overlap);
    r.max_overlap = std::max(r.max_overlap, overlap);
    prev = overlap;
  }
  r.duration = t_exit - t_enter;
  r.ke_after = ke();
  r.v_rel_after = sim.particles().v[1].x - sim.particles().v[0].x;
  return r;
}

double hertz_integral() { return std::tgamma(0.4) * std::tgamma(0.5) / (2.5 * std::tgamma(0.9)); }

TEST(HertzCollision, MaxOverlapAndDurationMatchClosedForm) {
  const double k_n = contact::ContactParams{}.k_n, m_eff = 0.5;
  for (double v0 : {0.1, 1.0, 3.0}) {
    const double delta_max = std::pow(5.0 * m_eff * v0 * v0 / (4.0 * k_n), 0.4);
    const double t_c = 2.0 * delta_max / v0 * hertz_integral();
    const double dt = t_c / 1000.0;  // ~1000 steps per contact: integration error far below the 1% tolerance
    const CollisionRecord r = collide(v0, dt, 0.0);
    SCOPED_TRACE(v0);
    test::report(("max overlap, v0=" + std::to_string(v0)).c_str(), r.max_overlap, delta_max);
    test::report(("contact time, v0=" + std::to_string(v0)).c_str(), r.duration, t_c);
    EXPECT_CLOSE_REL(r.max_overlap, delta_max, 0.01);  // issue's tolerance: 1%
    EXPECT_CLOSE_REL(r.duration, t_c, 0.01);
  }
}

TEST(HertzCollision, UnequalGrainsUseTheMeanDiameterAndReducedMass) {
  // d = 0.8 and 1.2: the law's d is the mean diameter (1.0) and m_eff = m1 m2 / (m1 + m2), m = d^3.
  const double d1 = 0.8, d2 = 1.2, v0 = 1.0;
  const double m1 = grain_mass(d1), m2 = grain_mass(d2), m_eff = m1 * m2 / (m1 + m2);
  const double k_n = contact::ContactParams{}.k_n, d = 0.5 * (d1 + d2);
  const double delta_max = std::pow(5.0 * m_eff * v0 * v0 * std::sqrt(d) / (4.0 * k_n), 0.4);
  const double t_c = 2.0 * delta_max / v0 * hertz_integral();
  const CollisionRecord r = collide(v0, t_c / 1000.0, 0.0, d1, d2);
  test::report("polydisperse pair: max overlap", r.max_overlap, delta_max);
  test::report("polydisperse pair: contact time", r.duration, t_c);
  EXPECT_CLOSE_REL(r.max_overlap, delta_max, 0.01);
  EXPECT_CLOSE_REL(r.duration, t_c, 0.01);
  EXPECT_CLOSE_REL(r.ke_after, r.ke_before, 1e-6);
}

TEST(HookeCollision, HalfPeriodOfTheLinearSpring) {
  // The Hookean variant, F = k_n delta: a contact is half a period of a harmonic oscillator,
  // t_c = pi sqrt(m_eff / k_n), whatever the speed, and delta_max = v0 sqrt(m_eff / k_n).
  const double k_n = contact::ContactParams{}.k_n, m_eff = 0.5;
  const double t_c = std::numbers::pi * std::sqrt(m_eff / k_n);
  for (double v0 : {0.1, 1.0}) {
    const CollisionRecord r = collide(v0, t_c / 1000.0, 0.0, 1.0, 1.0, "hooke");
    test::report(("hooke contact time, v0=" + std::to_string(v0)).c_str(), r.duration, t_c);
    EXPECT_CLOSE_REL(r.duration, t_c, 0.01);
    EXPECT_CLOSE_REL(r.max_overlap, v0 * std::sqrt(m_eff / k_n), 0.01);
  }
}

TEST(HertzCollision, EnergyConservedWithoutDamping) {
  // Velocity Verlet is symplectic; after the collision the energy error is O(dt^2) and small.
  // At dt = 1e-5 (about 1,850 steps per contact) it must be within 1e-6 relative.
  const CollisionRecord r = collide(1.0, 1e-5, 0.0);
  test::report("kinetic energy after/before, dt=1e-5", r.ke_after, r.ke_before);
  EXPECT_CLOSE_REL(r.ke_after, r.ke_before, 1e-6);
}

TEST(HertzCollision, PaperTimeStepResolvesContact) {
  // At the paper's dt = 1e-4 and an impact at sqrt(g d), a contact lasts ~185 steps.
  const CollisionRecord r = collide(1.0, 1e-4, 0.0);
  test::report("kinetic energy after/before, dt=1e-4", r.ke_after, r.ke_before);
  EXPECT_GT(r.duration / 1e-4, 150.0);
  EXPECT_CLOSE_REL(r.ke_after, r.ke_before, 1e-4);
}

}  // namespace
}  // namespace dem
