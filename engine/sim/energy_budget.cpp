#include "sim/energy_budget.hpp"

namespace dem {

double drive_power(const ParticleStore& p) {
  double power = 0.0;
  for (std::size_t j = 0; j < p.n_frozen; ++j) power -= dot(p.f[j], p.v[j]) + dot(p.t[j], p.w[j]);
  return power;
}

EnergyLevels energy_levels(const ParticleStore& p, const contact::ContactEnergy& step, const Vec3& gravity) {
  EnergyLevels e;
  for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) {
    e.kinetic_translational += 0.5 * p.mass[i] * norm2(p.v[i]);
    e.kinetic_rotational += 0.5 / p.inv_inertia[i] * norm2(p.w[i]);
    e.gravity -= p.mass[i] * dot(gravity, p.x[i]);
  }
  e.elastic_normal = step.elastic_normal;
  e.elastic_tangential = step.spring_after;
  return e;
}

void EnergyBudget::advance(const ParticleStore& p, const contact::ContactEnergy& step, const Vec3& gravity, double dt) {
  const double power = drive_power(p);
  const EnergyLevels levels = energy_levels(p, step, gravity);
  if (!started) {
    started = true;
    start = levels;
  } else {
    drive_work += 0.5 * dt * (last_drive_power + power);
    damping += 0.5 * dt * (last_damping_power + step.damping_power);
    sliding += step.slip_loss;
    stiffness += step.spring_before - now.elastic_tangential;
    ++steps;
  }
  now = levels;
  last_drive_power = power;
  last_damping_power = step.damping_power;
}

double EnergyBudget::residual() const {
  return drive_work + stiffness - damping - sliding - (now.total() - start.total());
}

}  // namespace dem
