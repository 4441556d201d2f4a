// Viscous normal damping, gamma_n m_eff v_n (Silbert et al. 2001, Eq. 1), and its absence.
// NoNormalDamping is a distinct type so that a scene without damping does no damping arithmetic.
#pragma once

namespace dem::contact {

struct ViscousNormalDamping {
  static constexpr const char* name = "viscous";
  static constexpr bool active = true;
  double gamma_n;
  template <class T>
  T force(const T& m_eff, const T& v_n) const { return gamma_n * m_eff * v_n; }
};

struct NoNormalDamping {
  static constexpr const char* name = "none";
  static constexpr bool active = false;
};

}  // namespace dem::contact
