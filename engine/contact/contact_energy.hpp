// The energy flows of contacts, tallied for a run that keeps an energy budget (sim/energy_budget.hpp).
// The laws fill a ContactEnergy only when handed one (one contact at a time, T = double); the batched
// step loop passes NoEnergyTally, so a run without a budget does none of this arithmetic, and the
// forces are the same bits either way (the tally only reads what the law computes).
#pragma once

namespace dem::contact {

struct NoEnergyTally {
  static constexpr bool active = false;
};

struct ContactEnergy {
  static constexpr bool active = true;
  // Rate at which the dashpots dissipate, m g d / tau: f gamma_n m_eff v_n^2 (normal damping), plus
  // -F_t . v_t of the tangential dashpot without history; with gamma_t > 0 under a spring, the dashpot's
  // share f gamma_t m_eff |v_t|^2 scaled by the Coulomb cap (an approximation; the paper has gamma_t = 0).
  double damping_power = 0.0;
  // Energy dissipated by Coulomb slip this step: over the slipping contacts, the work the grains did on the
  // contact (-F_t . v_t dt) less what its spring gained (1/2 f k_t (|ds|^2 after - before)).
  double slip_loss = 0.0;
  // 1/2 f k_t |ds|^2 over the springs: at this step's stiffness before its v_t dt (`before`), and after
  // the step's update (`after`). f = sqrt(delta/d) changes with the overlap, so the spring energy changes
  // between steps without work being done: before(n+1) - after(n) (energy_budget.hpp: "stiffness").
  double spring_before = 0.0;
  double spring_after = 0.0;
  // Normal elastic energy, the potential of k_n f(delta/d) delta: (2/5) k_n delta^2 f (Hertz), 1/2 k_n delta^2 (Hooke).
  double elastic_normal = 0.0;

  void reset() { *this = ContactEnergy{}; }
};

}  // namespace dem::contact
