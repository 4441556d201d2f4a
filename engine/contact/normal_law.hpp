// Normal elastic laws. Silbert et al., PRE 64, 051302 (2001), Eq. (1)-(2): every force term of the
// Hertzian model carries the factor sqrt(delta/d); the Hookean model is the same without it.
//   F_n = f(delta/d) (k_n delta n - gamma_n m_eff v_n),  f = sqrt(delta/d) (Hertz) or 1 (Hooke).
#pragma once

#include <cmath>

namespace dem::contact {

struct HertzNormal {
  static constexpr const char* name = "hertz";
  double k_n;
  // The factor shared by the elastic, damping and tangential terms.
  double scale(double overlap, double diameter) const { return std::sqrt(overlap / diameter); }
};

struct HookeNormal {
  static constexpr const char* name = "hooke";
  double k_n;
  double scale(double, double) const { return 1.0; }
};

}  // namespace dem::contact
