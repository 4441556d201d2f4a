#include "analysis/line_fit.hpp"

#include <algorithm>
#include <cmath>

namespace dem::analysis {

double LineFit::error_at(double x) const {
  return std::sqrt(std::max(0.0, a_err * a_err + 2.0 * x * cov_ab + x * x * b_err * b_err));
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err) {
  LineFit f;
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(err[i]) || err[i] <= 0.0) continue;
    const double w = 1.0 / (err[i] * err[i]);
    S += w, Sx += w * x[i], Sy += w * y[i], Sxx += w * x[i] * x[i], Sxy += w * x[i] * y[i];
    ++f.points;
  }
  const double D = S * Sxx - Sx * Sx;
  if (f.points < 2 || !(D > 0.0)) return f;
  f.a = (Sxx * Sy - Sx * Sxy) / D;
  f.b = (S * Sxy - Sx * Sy) / D;
  double var_a = Sxx / D, var_b = S / D, cov = -Sx / D;
  double chi2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(err[i]) || err[i] <= 0.0) continue;
    const double r = (y[i] - f.at(x[i])) / err[i];
    chi2 += r * r;
  }
  const std::size_t dof = f.points - 2;
  f.chi2_per_dof = dof > 0 ? chi2 / static_cast<double>(dof) : NAN;
  if (dof > 0 && f.chi2_per_dof > 1.0) {
    var_a *= f.chi2_per_dof, var_b *= f.chi2_per_dof, cov *= f.chi2_per_dof;
    f.scaled = true;
  }
  f.a_err = std::sqrt(var_a), f.b_err = std::sqrt(var_b), f.cov_ab = cov;
  f.ok = true;
  return f;
}

}  // namespace dem::analysis
