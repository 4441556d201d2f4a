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

// What the trial step (3) of a tangential law leaves for its cap (4): the trial force, its square, the
// Coulomb bound mu |F_n|, and the damping term (zero unless damped).
template <class T>
struct TangentialTrial {
  Vec3T<T> ft, damping;
  T ft2, cap;
};

// Each tangential law comes in steps, so that a batch kernel can run one step over several batches
// before the next (more independent work in flight): rotate_history (CoulombSpring only), trial and
// capped. evaluate() runs them in order; the same operations either way, so the same bits.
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
    const T s2 = rotate_history(k.n, shear);
    return capped(k, scale, trial(k, scale, fn, shear, s2, dt, tally), shear, s2, dt, tally);
  }

  // 1. Keeps Delta s_t in the tangent plane of normal n, preserving its length (a zero history stays
  // zero). Returns |Delta s_t|^2 before, which the energy tally needs.
  template <class T>
  [[gnu::always_inline]] T rotate_history(const Vec3T<T>& n, Vec3T<T>& shear) const {
    const T s2 = norm2(shear);
    shear -= dot(shear, n) * n;
    const T p2 = norm2(shear);
    shear *= select(p2 > 0.0, sqrt_of(s2 / p2), constant<T>(1.0));
    return s2;
  }

  // 2. accumulates the tangential displacement; 3. the trial force.
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] TangentialTrial<T> trial(const PairKinematics<T>& k, const T& scale, const T& fn, Vec3T<T>& shear,
                                                  const T& s2, double dt, Tally* tally = nullptr) const {
    if constexpr (Tally::active) tally->spring_before += 0.5 * k_t * scale * s2;
    (void)s2;
    (void)tally;
    shear += k.v_t * constant<T>(dt);
    TangentialTrial<T> t{};
    if constexpr (Damped) t.damping = (gamma_t * k.m_eff) * k.v_t;
    t.ft = -scale * (k_t * shear + t.damping);
    t.ft2 = norm2(t.ft);
    t.cap = mu * abs_of(fn);
    return t;
  }

  // 4. Coulomb cap: the grains slip; Delta s_t becomes the elastic displacement of the capped force.
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] Vec3T<T> capped(const PairKinematics<T>& k, const T& scale, const TangentialTrial<T>& t,
                                         Vec3T<T>& shear, const T& s2, double dt, Tally* tally = nullptr) const {
    const T& ft2 = t.ft2;
    const T& cap = t.cap;
    const auto slips = ft2 > cap * cap;
    Vec3T<T> ft = t.ft;
    ft *= select(slips, cap / sqrt_of(ft2), constant<T>(1.0));
    const Vec3T<T> slipped = (-1.0 / k_t) * ((1.0 / scale) * ft + t.damping);
    shear = {select(slips, slipped.x, shear.x), select(slips, slipped.y, shear.y), select(slips, slipped.z, shear.z)};
    if constexpr (Tally::active) {
      const T after2 = norm2(shear);
      tally->spring_after += 0.5 * k_t * scale * after2;
      // A slipping contact: the work the grains did on it this step, -F_t . v_t dt, less what its spring
      // gained, is what the slip dissipated.
      if (slips) tally->slip_loss += 0.5 * k_t * scale * (s2 - after2) - dot(ft, k.v_t) * dt;
      if constexpr (Damped) tally->damping_power += scale * gamma_t * k.m_eff * norm2(k.v_t) * (slips ? cap / sqrt_of(ft2) : 1.0);
    }
    (void)s2;
    (void)dt;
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
  [[gnu::always_inline]] Vec3T<T> evaluate(const PairKinematics<T>& k, const T& scale, const T& fn, Vec3T<T>& shear,
                                           double dt, Tally* tally = nullptr) const {
    return capped(k, scale, trial(k, scale, fn, shear, T{}, dt, tally), shear, T{}, dt, tally);
  }

  // The trial force: the dashpot alone.
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] TangentialTrial<T> trial(const PairKinematics<T>& k, const T& scale, const T& fn, Vec3T<T>& /*shear*/,
                                                  const T& /*s2*/, double /*dt*/, Tally* /*tally*/ = nullptr) const {
    TangentialTrial<T> t{};
    t.ft = (-scale * (gamma_t * k.m_eff)) * k.v_t;
    t.ft2 = norm2(t.ft);
    t.cap = mu * abs_of(fn);
    return t;
  }

  // The Coulomb cap.
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] Vec3T<T> capped(const PairKinematics<T>& k, const T& /*scale*/, const TangentialTrial<T>& t,
                                         Vec3T<T>& /*shear*/, const T& /*s2*/, double /*dt*/, Tally* tally = nullptr) const {
    Vec3T<T> ft = t.ft;
    ft *= select(t.ft2 > t.cap * t.cap, t.cap / sqrt_of(t.ft2), constant<T>(1.0));
    if constexpr (Tally::active) tally->damping_power -= dot(ft, k.v_t);
    (void)k;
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
