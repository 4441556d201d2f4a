// Numeric contact parameters as a scene states them (reduced units d = m = g = 1).
// Defaults are the paper's (Cheng et al., PRL 96, 038001 (2006)): Silbert et al.'s Hertzian model.
#pragma once

#include <string>

namespace dem::contact {

struct ContactParams {
  std::string normal_law = "hertz";  // "hertz" or "hooke"
  double k_n = 2.0e5;                // normal stiffness, m g / d
  double k_t = 2.0e5 * 2.0 / 7.0;    // tangential stiffness, m g / d
  double gamma_n = 50.0;             // normal damping, sqrt(g / d)
  double gamma_t = 0.0;              // tangential damping, sqrt(g / d)
  double mu = 0.5;                   // grain-grain friction coefficient
  double mu_wall = 0.5;              // grain-wall friction coefficient
  std::string tangential = "spring"; // "spring" (Silbert et al.: elastic history) or "viscous" (no history)
  std::string precision = "double";  // grain-grain laws in "double" or "single" (float) lanes

  bool viscous() const { return tangential == "viscous"; }
  bool single_precision() const { return precision == "single"; }
  bool friction() const { return (mu > 0.0 || mu_wall > 0.0) && (viscous() ? gamma_t > 0.0 : k_t > 0.0); }
};

}  // namespace dem::contact
