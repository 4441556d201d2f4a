// Tangential contact forces.
//
// CoulombSpring: the elastic tangential displacement Delta s_t of Silbert et al. (2001), Eq. (1)-(3):
//   F_t = -f(delta/d) (k_t Delta s_t + gamma_t m_eff v_t),  truncated to |F_t| <= mu |F_n|.
// Delta s_t lives for the contact's lifetime. Each step, in this order (cf. Luding, Granular Matter 10,
// 235 (2008), Sec. 2.2.2):
//   1. rotate it into the current tangent plane, keeping its length (the contact frame turns);
//   2. add v_t dt;
//   3. evaluate F_t;
//   4. if |F_t| > mu |F_n|, scale F_t onto the Coulomb cone and reset Delta s_t to the elastic
//      displacement that the capped force implies (the grains slip).
// Damped = false removes the gamma_t term at compile time (the paper uses gamma_t = 0).
//
// ViscousFriction: the simplification without tangential history (Haff & Werner, Powder Technol. 48,
// 239 (1986); LAMMPS pair gran/hooke and gran/hertz without history): a dashpot on the tangential
// velocity, F_t = -f(delta/d) gamma_t m_eff v_t, truncated to |F_t| <= mu |F_n|. No spring, so no
// static friction: a contact at rest carries no tangential force. Cheaper (no per-contact state).
//
// NoTangential: frictionless contacts; no history is stored and no torque is computed.
#pragma once

#include <cmath>

#include "contact/contact_energy.hpp"
#include "contact/pair_kinematics.hpp"
#include "core/vec3.hpp"

namespace dem::contact {

template <bool Damped>
struct CoulombSpring {
  static constexpr const char* name = Damped ? "coulomb-damped" : "coulomb";
  static constexpr bool active = true;
  static constexpr bool stores_history = true;
  double k_t;
  double gamma_t;  // ignored unless Damped
  double mu;

  // Updates `shear` (Delta s_t) and returns F_t on i. `scale` is the normal law's f(delta/d) and
  // `fn` the magnitude of the normal force. Branch-free (select), so that a batch of contacts takes
  // one path; for one contact the result is that of the branches written out.
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] Vec3T<T> evaluate(const PairKinematics<T>& k, const T& scale, const T& fn, Vec3T<T>& shear,
                                           double dt, Tally* tally = nullptr) const {
    // 1. keep Delta s_t in the tangent plane, preserving its length (a zero history stays zero)
    const T s2 = norm2(shear);
    shear -= dot(shear, k.n) * k.n;
    const T p2 = norm2(shear);
    shear *= select(p2 > 0.0, sqrt_of(s2 / p2), constant<T>(1.0));
    if constexpr (Tally::active) tally->spring_before += 0.5 * k_t * scale * s2;
    // 2. accumulate the tangential displacement
    shear += k.v_t * constant<T>(dt);
    // 3. trial force
    Vec3T<T> damping{};
    if constexpr (Damped) damping = (gamma_t * k.m_eff) * k.v_t;
    Vec3T<T> ft = -scale * (k_t * shear + damping);
    // 4. Coulomb cap: the grains slip; Delta s_t becomes the elastic displacement of the capped force
    const T ft2 = norm2(ft);
    const T cap = mu * abs_of(fn);
    const auto slips = ft2 > cap * cap;
    ft *= select(slips, cap / sqrt_of(ft2), constant<T>(1.0));
    const Vec3T<T> slipped = (-1.0 / k_t) * ((1.0 / scale) * ft + damping);
    shear = {select(slips, slipped.x, shear.x), select(slips, slipped.y, shear.y), select(slips, slipped.z, shear.z)};
    if constexpr (Tally::active) {
      const T after2 = norm2(shear);
      tally->spring_after += 0.5 * k_t * scale * after2;
      // A slipping contact: the work the grains did on it this step, -F_t . v_t dt, less what its spring
      // gained, is what the slip dissipated.
      if (slips) tally->slip_loss += 0.5 * k_t * scale * (s2 - after2) - dot(ft, k.v_t) * dt;
      if constexpr (Damped) tally->damping_power += scale * gamma_t * k.m_eff * norm2(k.v_t) * (slips ? cap / sqrt_of(ft2) : 1.0);
    }
    (void)tally;
    return ft;
  }
};

struct ViscousFriction {
  static constexpr const char* name = "viscous";
  static constexpr bool active = true;
  static constexpr bool stores_history = false;
  double k_t;  // unused: the same parameters as CoulombSpring
  double gamma_t;
  double mu;

  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] Vec3T<T> evaluate(const PairKinematics<T>& k, const T& scale, const T& fn, Vec3T<T>& /*shear*/,
                                           double /*dt*/, Tally* tally = nullptr) const {
    Vec3T<T> ft = (-scale * (gamma_t * k.m_eff)) * k.v_t;
    const T ft2 = norm2(ft);
    const T cap = mu * abs_of(fn);
    ft *= select(ft2 > cap * cap, cap / sqrt_of(ft2), constant<T>(1.0));
    if constexpr (Tally::active) tally->damping_power -= dot(ft, k.v_t);
    (void)tally;
    return ft;
  }
};

struct NoTangential {
  static constexpr const char* name = "none";
  static constexpr bool active = false;
  static constexpr bool stores_history = false;
};

}  // namespace dem::contact
