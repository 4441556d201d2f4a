// Coulomb friction: a sphere launched sliding (no spin) on a flat frictional floor under gravity.
// Closed form (e.g. Shäfer, Dippel & Wolf, J. Phys. I France 6, 5 (1996)): while it slides the contact
// force is mu m g, so v(t) = v0 - mu g t; it stops slipping when v = R omega, after which it rolls at
// v = v0 / (1 + I/(m a^2)) = 5/7 v0 (angular momentum about the contact point is conserved), where the
// lever arm a = R - delta_eq differs from R by 7e-4 R: a 4e-4 relative shift, inside the 1% tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/assert_close.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

struct Trace {
  std::vector<double> t, vx, wy;
};

Trace slide(double v0, double mu, double dt, const char* tangential = "spring", double gamma_t = 0.0) {
  ParticleStore p;
  // Start at the static Hertz overlap, m g = k_n delta^{3/2} / sqrt(d): the normal mode (~74 rad/tau) is
  // only weakly damped (decay ~0.5 / tau), so a drop from zero overlap would still ring at launch.
  const double delta_eq = std::cbrt(std::pow(1.0 / contact::ContactParams{}.k_n, 2.0));
  p.add({0, 0, 0.5 - delta_eq}, {}, 1.0, Family::mobile, 0);
  SimulationParams sp;
  sp.dt = dt;
  sp.contact.mu = sp.contact.mu_wall = mu;
  sp.contact.tangential = tangential;
  sp.contact.gamma_t = gamma_t;
  sp.walls.floor = walls::PlaneWall{0.0};
  Simulation sim(std::move(p), sp);
  sim.run(static_cast<long>(1.0 / dt));  // come to rest on the floor (gamma_n damps the bounce)
  sim.mutable_particles().v[0] = {v0, 0, 0};
  sim.mutable_particles().w[0] = {};
  const long t0 = sim.step();
  Trace tr;
  for (long k = 0; k < static_cast<long>(2.5 / dt); ++k) {
    sim.run(1);
    tr.t.push_back((sim.step() - t0) * dt);
    tr.vx.push_back(sim.particles().v[0].x);
    tr.wy.push_back(sim.particles().w[0].y);
  }
  return tr;
}

// Least-squares slope of vx over t in [a, b].
double slope(const Trace& tr, double a, double b) {
  double n = 0, st = 0, sv = 0, stt = 0, stv = 0;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= a && tr.t[k] <= b) {
      n += 1, st += tr.t[k], sv += tr.vx[k], stt += tr.t[k] * tr.t[k], stv += tr.t[k] * tr.vx[k];
    }
  return (n * stv - st * sv) / (n * stt - st * st);
}

double mean_v(const Trace& tr, double a, double b) {
  double n = 0, s = 0;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= a && tr.t[k] <= b) n += 1, s += tr.vx[k];
  return s / n;
}

TEST(SlidingFriction, DeceleratesAtMuGThenRollsAtFiveSevenths) {
  const double v0 = 1.0, mu = 0.5;
  const Trace tr = slide(v0, mu, 1e-4);
  const double t_stick = 2.0 / 7.0 * v0 / mu;  // 0.571 tau
  // Slope over the middle of the sliding phase. 1%: the tolerance; the normal force is mg.
  const double a = slope(tr, 0.05, t_stick - 0.1);
  test::report("sliding deceleration / (mu g)", -a / mu, 1.0);
  EXPECT_CLOSE_REL(-a, mu * 1.0, 0.01);
  // Rolling: the undamped tangential spring (gamma_t = 0) rings at ~60 rad/tau with an amplitude of
  // ~1% of v; averaging over ~15 periods leaves well under 0.1%.
  const double v_roll = mean_v(tr, t_stick + 0.3, 2.5);
  test::report("rolling speed / v0", v_roll / v0, 5.0 / 7.0);
  EXPECT_CLOSE_REL(v_roll, 5.0 / 7.0 * v0, 0.01);
}

// The same on a frozen grain so large (d = 2000) that its top is flat to 1e-3 over the slide: this runs
// the grain-grain path (lever arms at the intersection plane, spins of both partners, m_eff of a frozen
// partner) instead of the wall path. The law's d is the mean diameter, 1000.5: the static overlap is
// then 2.9e-3 d and the lever arm R - delta lowers the rolling speed by 0.26% (the path's 1e-3 curvature
// adds ~0.1%), well inside 1%.
TEST(SlidingFriction, OnAHugeFrozenGrainDeceleratesAtMuGThenRolls) {
  const double v0 = 1.0, mu = 0.5, big = 2000.0, dt = 1e-4;
  const double d_mean = 0.5 * (1.0 + big);
  const double delta_eq = std::pow(std::sqrt(d_mean) / contact::ContactParams{}.k_n, 2.0 / 3.0);
  ParticleStore p;
  p.add({0, 0, -0.5 * big}, {}, big, Family::frozen_static, 0);
  p.add({0, 0, 0.5 - delta_eq}, {}, 1.0, Family::mobile, 1);
  SimulationParams sp;
  sp.dt = dt;
  sp.contact.mu = sp.contact.mu_wall = mu;
  Simulation sim(std::move(p), sp);
  sim.run(static_cast<long>(1.0 / dt));
  sim.mutable_particles().v[1] = {v0, 0, 0};
  sim.mutable_particles().w[1] = {};
  Trace tr;
  const long t0 = sim.step();
  for (long k = 0; k < static_cast<long>(2.5 / dt); ++k) {
    sim.run(1);
    tr.t.push_back((sim.step() - t0) * dt);
    tr.vx.push_back(sim.particles().v[1].x);
    tr.wy.push_back(sim.particles().w[1].y);
  }
  const double t_stick = 2.0 / 7.0 * v0 / mu;
  const double a = slope(tr, 0.05, t_stick - 0.1);
  const double v_roll = mean_v(tr, t_stick + 0.3, 2.5);
  test::report("on a frozen grain: deceleration / (mu g)", -a / mu, 1.0);
  test::report("on a frozen grain: rolling speed / v0", v_roll / v0, 5.0 / 7.0);
  EXPECT_CLOSE_REL(-a, mu, 0.01);
  EXPECT_CLOSE_REL(v_roll, 5.0 / 7.0 * v0, 0.01);
  EXPECT_GT(tr.wy.back(), 0.0);  // rolls forward: omega_y > 0 for motion along +x
}

// Without tangential history (contact.tangential = "viscous") the same closed form holds: while the
// dashpot force exceeds the cap the grain slides at mu g, and whatever the tangential law, angular
// momentum about the contact point is conserved, so it ends rolling at 5/7 v0. gamma_t = 2e4 puts the
// dashpot force (sqrt(delta/d) gamma_t m v_t ~ 340 v_t) over the cap mu m g for all v_t > 1.5e-3 d/tau:
// the sliding phase is the spring's to 1%; the slip then dies within ~1e-3 tau.
TEST(SlidingFriction, WithoutHistoryAlsoDeceleratesAtMuGThenRollsAtFiveSevenths) {
  const double v0 = 1.0, mu = 0.5;
  const Trace tr = slide(v0, mu, 1e-4, "viscous", 2e4);
  const double t_stick = 2.0 / 7.0 * v0 / mu;
  const double a = slope(tr, 0.05, t_stick - 0.1);
  test::report("viscous: sliding deceleration / (mu g)", -a / mu, 1.0);
  EXPECT_CLOSE_REL(-a, mu, 0.01);
  const double v_roll = mean_v(tr, t_stick + 0.3, 2.5);
  test::report("viscous: rolling speed / v0", v_roll / v0, 5.0 / 7.0);
  EXPECT_CLOSE_REL(v_roll, 5.0 / 7.0 * v0, 0.01);
}

TEST(SlidingFriction, FrictionlessFloorNeverSlowsTheGrain) {
  const Trace tr = slide(1.0, 0.0, 1e-4);
  EXPECT_DOUBLE_EQ(tr.vx.back(), 1.0);
  EXPECT_DOUBLE_EQ(tr.wy.back(), 0.0);
}

}  // namespace
}  // namespace dem
