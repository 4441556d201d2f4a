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
    const T scale = normal.scale(k.overlap_ratio);
    T fn = normal.k_n * k.overlap;
    if constexpr (Tally::active) tally->elastic_normal += Normal::energy_factor * fn * k.overlap * scale;
    if constexpr (Damping::active) {
      fn -= damping.force(k.m_eff, k.v_n);
      if constexpr (Tally::active) tally->damping_power += scale * damping.force(k.m_eff, k.v_n) * k.v_n;
    }
    fn *= scale;
    ContactForce<T> out{fn * k.n, {}};
    if constexpr (Tangential::active) {
      out.tangential = tangential.evaluate(k, scale, fn, shear, dt, tally);
      out.force += out.tangential;
    }
    (void)shear;
    (void)dt;
    (void)tally;
    return out;
  }
};

}  // namespace dem::contact
