#include "pipeline/pooled_onset.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/onset_fit.hpp"
#include "pipeline/json_numbers.hpp"

namespace dem::app {

PooledOnset pooled_onset(const std::vector<SweepPoint>& sweep, std::size_t n) {
  std::vector<double> hs(n), hs_err(n), hs_err_fixed(n), lambdas(n), lambda_err(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> H, a, e, e_fixed;
    for (const auto& p : sweep) {
      const auto& numbers = p.ensemble->at("numbers");
      const double h_m = number_at(numbers.at("H_measured_over_Rs").at("values"), k);
      H.push_back(std::isfinite(h_m) ? h_m : p.H_over_Rs);
      const auto& q = numbers.at("a");
      a.push_back(number_at(q.at("values"), k));
      e.push_back(number_at(q.at("errors"), k));
      e_fixed.push_back(number_at(q.at("errors_fixed"), k));
    }
    const auto f = analysis::fit_onset(H, a, e);
    const auto f_fixed = analysis::fit_onset(H, a, e_fixed);
    // A fit counts if it converged to an onset inside the heights it was fitted on: an H* below 0 or
    // above the tallest H is an extrapolation the points do not support (a flagged fit, as analyze flags).
    double top = 0.0;
    for (const double h : H) top = std::max(top, h);
    auto inside = [&](const analysis::OnsetFit& g) { return g.converged && g.h_star > 0.0 && g.h_star < top; };
    hs[k] = inside(f) ? f.h_star : NAN, hs_err[k] = inside(f) ? f.h_star_err : NAN;
    hs_err_fixed[k] = inside(f_fixed) ? f_fixed.h_star_err : NAN;
    lambdas[k] = inside(f) ? f.lambda : NAN, lambda_err[k] = inside(f) ? f.lambda_err : NAN;
  }
  return {analysis::pool(hs, hs_err), analysis::pool(hs, hs_err_fixed), analysis::pool(lambdas, lambda_err), hs, hs_err};
}

}  // namespace dem::app
