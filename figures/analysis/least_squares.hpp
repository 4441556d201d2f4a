// Weighted nonlinear least squares by Levenberg-Marquardt (Marquardt, J. SIAM 11, 431 (1963)), for the
// few-parameter fits of the figures. Jacobians by central differences: the models are smooth and cheap.
#pragma once

#include <functional>
#include <vector>

namespace dem::analysis {

struct FitResult {
  std::vector<double> params, errors;  // best fit and 1-sigma errors (sqrt of the covariance diagonal,
                                       // scaled by chi^2/dof so they hold even if the errors are off by a factor)
  double chi2_per_dof = 0.0;
  int iterations = 0;
  bool converged = false;
};

using Model = std::function<double(double x, const std::vector<double>& params)>;

// Minimises sum ((y - model(x, p)) / sigma)^2 from `start`. sigma <= 0 or non-finite points are skipped.
FitResult fit_least_squares(const Model& model, const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& sigma, std::vector<double> start, int max_iterations = 200);

}  // namespace dem::analysis
