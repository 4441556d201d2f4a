#include "analysis/onset_fit.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/least_squares.hpp"

namespace dem::analysis {

OnsetFit fit_onset(const std::vector<double>& H, const std::vector<double>& a, const std::vector<double>& a_err) {
  std::vector<double> x, y, e;
  for (std::size_t i = 0; i < H.size(); ++i)
    if (std::isfinite(a[i]) && a[i] > 0.0) x.push_back(H[i]), y.push_back(a[i]), e.push_back(std::max(std::isfinite(a_err[i]) ? a_err[i] : 0.0, 1e-3));
  OnsetFit out;
  out.points = x.size();
  if (x.size() < 3) return out;
  const auto f = fit_least_squares([](double h, const std::vector<double>& p) { return std::min(1.0, std::exp(-(h - p[0]) / p[1])); },
                                   x, y, e, {0.5, 0.3});
  out.h_star = f.params[0], out.h_star_err = f.errors[0];
  out.lambda = f.params[1], out.lambda_err = f.errors[1];
  out.chi2_per_dof = f.chi2_per_dof;
  out.converged = f.converged;
  return out;
}

}  // namespace dem::analysis
