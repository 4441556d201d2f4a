// The onset H* of axial shear (Cheng et al. 2006, Fig. 5 inset): the offset a of the axial gaussian
// approaches 1 exponentially as H falls, and extrapolating to a = 1 gives H*. Fitted as
// a = min(1, exp(-(H - H*)/lambda)): a = 1 below H* (no axial shear), exponential above.
#pragma once

#include <cstddef>
#include <vector>

namespace dem::analysis {

struct OnsetFit {
  double h_star = 0.0, h_star_err = 0.0, lambda = 0.0, lambda_err = 0.0;  // in the unit of H
  double chi2_per_dof = 0.0;
  std::size_t points = 0;
  bool converged = false;  // also false with fewer than 3 points (nothing fitted)
};

// Points with a finite a > 0 are used; their errors are floored at 1e-3 (an offset known better than
// that would alone decide the fit).
OnsetFit fit_onset(const std::vector<double>& H, const std::vector<double>& a, const std::vector<double>& a_err);

}  // namespace dem::analysis
