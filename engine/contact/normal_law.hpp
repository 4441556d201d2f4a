// Normal elastic laws. Silbert et al., PRE 64, 051302 (2001), Eq. (1)-(2): every force term of the
// Hertzian model carries the factor sqrt(delta/d); the Hookean model is the same without it.
//   F_n = f(delta/d) (k_n delta n - gamma_n m_eff v_n),  f = sqrt(delta/d) (Hertz) or 1 (Hooke).
#pragma once

#include "core/lanes.hpp"

namespace dem::contact {

struct HertzNormal {
  static constexpr const char* name = "hertz";
  // Elastic energy k_n delta^2 f(delta/d) times this: the integral of k_n delta^{3/2} / sqrt(d) is 2/5 of it.
  static constexpr double energy_factor = 0.4;
  double k_n;
  // The factor shared by the elastic, damping and tangential terms, of delta/d.
  template <class T>
  T scale(const T& overlap_ratio) const { return sqrt_of(overlap_ratio); }
};

struct HookeNormal {
  static constexpr const char* name = "hooke";
  static constexpr double energy_factor = 0.5;  // 1/2 k_n delta^2
  double k_n;
  template <class T>
  T scale(const T&) const { return constant<T>(1.0); }
};

}  // namespace dem::contact
