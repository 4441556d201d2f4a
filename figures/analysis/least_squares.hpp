// Weighted nonlinear least squares for the few-parameter fits of the figures: Levenberg-Marquardt as
// MINPACK's lmder does it (More, "The Levenberg-Marquardt algorithm: implementation and theory", LNM 630
// (1978)), through Eigen's port of it; Jacobians by central differences (the models are smooth and cheap).
// A fit that fails says so: `converged` is true only if the minimiser stopped on one of MINPACK's
// convergence tests, the point is a minimum (the best linearised step left would move the parameters by
// less than 1e-3 of their errors, or else chi^2 rises every way it is probed: a kink), and every
// parameter is determined by the data (the weighted Jacobian has full rank and is not ill-conditioned).
// `reason` says which.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace dem::analysis {

struct FitResult {
  std::vector<double> params, errors;  // best fit and 1-sigma errors (sqrt of the covariance diagonal,
                                       // scaled by chi^2/dof so they hold even if the errors are off by a factor);
                                       // an error is NaN for a parameter the data do not determine (rank deficient)
  double chi2_per_dof = 0.0;
  int iterations = 0;  // Jacobian evaluations (outer Levenberg-Marquardt iterations)
  bool converged = false;
  // Why it stopped. Converged: "converged: step" (relative parameter change below xtol), "converged:
  // chi^2 reduction" (actual and predicted relative reductions below ftol), "converged: gradient"
  // (scaled gradient below gtol), "converged: kink ..." (a minimum where chi^2 is not smooth, e.g. the
  // onset fit's H* on a data point; its errors come from the central differences' average slopes).
  // Not converged: "max iterations" (also when spent restarting from a collapsed trust region while
  // chi^2 still fell), "stuck: ..." (zero gradient: the model is flat in every parameter; non-finite
  // values), "rank deficient: parameter k" (or "parameters i, k": only a combination of them is
  // determined), "ill-conditioned: condition number ..." (above 1e4 with unit-norm columns).
  std::string reason;
};

using Model = std::function<double(double x, const std::vector<double>& params)>;

// Minimises sum ((y - model(x, p)) / sigma)^2 from `start`, for at most max_iterations Jacobian
// evaluations. sigma <= 0 or non-finite points are skipped. Throws std::invalid_argument if fewer
// usable points than parameters + 1 remain.
FitResult fit_least_squares(const Model& model, const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& sigma, std::vector<double> start, int max_iterations = 200);

}  // namespace dem::analysis
