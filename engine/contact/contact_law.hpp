// A contact law composed at compile time from one normal law, one normal damping and one tangential
// law. The step loop is instantiated once per composition, so an effect a scene does not name is
// absent from the machine code (no damping multiply, no history, no torque). Each law is written once,
// for T = double (one contact) and T = Lanes (a batch of contacts, core/lanes.hpp).
#pragma once

#include "contact/contact_energy.hpp"
#include "contact/normal_damping.hpp"
#include "contact/normal_law.hpp"
#include "contact/pair_kinematics.hpp"
#include "contact/tangential_law.hpp"

namespace dem::contact {

template <class Normal, class Damping, class Tangential>
struct ContactLaw {
  using normal_type = Normal;
  using damping_type = Damping;
  using tangential_type = Tangential;
  static constexpr bool has_history = Tangential::stores_history;

  Normal normal;
  Damping damping;
  Tangential tangential;

  // Force on i for the contact `k`. `shear` is the contact's Delta s_t (untouched without friction).
  // With a ContactEnergy tally (T = double), the contact's energy flows are added to it.
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] ContactForce<T> evaluate(const PairKinematics<T>& k, Vec3T<T>& shear, double dt,
                                                  Tally* tally = nullptr) const {
    const T before = prepare(k, shear);
    return finish(k, shear, before, trial(k, shear, before, dt, tally), dt, tally);
  }

  // evaluate() in three steps, for a batch kernel that runs each step over several batches before the
  // next, so that more independent work is in flight than one batch's chain of square roots and
  // divisions (sim/pair_kernel.hpp). The same operations, so the same bits.
  //
  // 1. The history turned into the contact's tangent plane; returns |Delta s_t|^2 before.
  template <class T>
  [[gnu::always_inline]] T prepare(const PairKinematics<T>& k, Vec3T<T>& shear) const {
    if constexpr (has_history) return tangential.rotate_history(k.n, shear);
    else return (void)k, (void)shear, T{};
  }

  // 2. The normal force and the tangential trial force.
  template <class T>
  struct TrialOf {
    T scale, fn;
    TangentialTrial<T> tangential;
  };
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] TrialOf<T> trial(const PairKinematics<T>& k, Vec3T<T>& shear, const T& before, double dt,
                                          Tally* tally = nullptr) const {
    TrialOf<T> out{};
    out.scale = normal.scale(k.overlap_ratio);
    const T& scale = out.scale;
    T fn = normal.k_n * k.overlap;
    if constexpr (Tally::active) tally->elastic_normal += Normal::energy_factor * fn * k.overlap * scale;
    if constexpr (Damping::active) {
      fn -= damping.force(k.m_eff, k.v_n);
      if constexpr (Tally::active) tally->damping_power += scale * damping.force(k.m_eff, k.v_n) * k.v_n;
    }
    fn *= scale;
    out.fn = fn;
    if constexpr (Tangential::active) out.tangential = tangential.trial(k, scale, fn, shear, before, dt, tally);
    (void)shear;
    (void)before;
    (void)dt;
    (void)tally;
    return out;
  }

  // 3. The Coulomb cap and the total force.
  template <class T, class Tally = NoEnergyTally>
  [[gnu::always_inline]] ContactForce<T> finish(const PairKinematics<T>& k, Vec3T<T>& shear, const T& before, const TrialOf<T>& t,
                                                double dt, Tally* tally = nullptr) const {
    ContactForce<T> out{t.fn * k.n, {}};
    if constexpr (Tangential::active) {
      out.tangential = tangential.capped(k, t.scale, t.tangential, shear, before, dt, tally);
      out.force += out.tangential;
    }
    (void)shear;
    (void)before;
    (void)dt;
    (void)tally;
    return out;
  }
};

}  // namespace dem::contact
