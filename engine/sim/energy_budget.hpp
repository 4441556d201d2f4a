// The energy budget of a run: where the work the rotating disk does goes. Kept only when asked
// (Simulation::enable_energy_budget; spec key output.energy_budget), since tallying the contacts'
// energy flows needs the one-contact force path (the same forces, bit for bit, at a measured price).
//
// Over the budget's span, with every term in m g d:
//   drive_work + stiffness = damping + sliding + delta(kinetic + gravity + elastic) + residual
// drive_work  the work of the prescribed disk, integral of -sum (F_j . v_j + T_j . w_j) over its frozen
//             grains (the power they feed into the grains they touch);
// damping     the dashpots' dissipation, integral of f gamma_n m_eff v_n^2 (contact/contact_energy.hpp);
// sliding     the energy Coulomb slip dissipates: per slipping contact and step, the work the grains do
//             on it (-F_t . v_t dt) less what its spring gains;
// stiffness   the work done on the springs by their stiffness changing, 1/2 (f(n+1) - f(n)) k_t |ds|^2
//             summed: the Hertzian spring k_t sqrt(delta/d) of Silbert et al. (2001) is not conservative;
// kinetic     translational and rotational, of the mobile grains; gravity -sum m g . x over them;
// elastic     the normal springs' potential and the tangential springs' 1/2 f k_t |ds|^2.
// Powers are integrated by the trapezoid rule over steps. The residual is first order in dt (measured:
// EnergyBudget.ResidualIsFirstOrderInDt...): the dashpot and Coulomb slip are evaluated with the half-step
// velocities of velocity Verlet, a lag of dt/2 in every velocity-dependent force. Without them (undamped,
// frictionless) what is left is the integrator's O(dt^2) energy error.
#pragma once

#include "contact/contact_energy.hpp"
#include "core/vec3.hpp"
#include "particles/particle_store.hpp"

namespace dem {

struct EnergyLevels {
  double kinetic_translational = 0.0;
  double kinetic_rotational = 0.0;
  double gravity = 0.0;
  double elastic_normal = 0.0;
  double elastic_tangential = 0.0;
  double total() const {
    return kinetic_translational + kinetic_rotational + gravity + elastic_normal + elastic_tangential;
  }
};

struct EnergyBudget {
  bool started = false;  // false until the first tallied step sets `start`
  long steps = 0;        // steps integrated since the start
  double drive_work = 0.0;
  double damping = 0.0;
  double sliding = 0.0;
  double stiffness = 0.0;
  EnergyLevels start, now;
  // The last step's rates, for the trapezoid rule and the stiffness term.
  double last_drive_power = 0.0;
  double last_damping_power = 0.0;

  // Adds the step just completed (forces of this step in p.f, p.t; velocities after the final kick).
  void advance(const ParticleStore& p, const contact::ContactEnergy& step, const Vec3& gravity, double dt);
  // drive_work + stiffness - damping - sliding - (now - start).total(): what the terms leave unexplained.
  double residual() const;
};

// The power the prescribed frozen grains feed into the mobile ones: -sum (F_j . v_j + T_j . w_j).
double drive_power(const ParticleStore& p);
EnergyLevels energy_levels(const ParticleStore& p, const contact::ContactEnergy& step, const Vec3& gravity);

}  // namespace dem
