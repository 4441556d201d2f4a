#include "analysis/profile_fits.hpp"

#include <algorithm>
#include <cmath>

namespace dem::analysis {

std::vector<double> fit_weights(const std::vector<double>& err) {
  constexpr double kModelFloor = 0.01;  // of Omega; see the header
  std::vector<double> s(err.size());
  for (std::size_t i = 0; i < err.size(); ++i) s[i] = std::hypot(err[i], kModelFloor);
  return s;
}

double max_shear_radius(const std::vector<double>& r, const std::vector<double>& y) {
  const std::size_t n = r.size();
  if (n < 5) return NAN;
  std::vector<double> smooth(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double left = y[i > 0 ? i - 1 : i], right = y[i + 1 < n ? i + 1 : i];
    smooth[i] = 0.25 * left + 0.5 * y[i] + 0.25 * right;
  }
  std::vector<double> rate(n, -INFINITY);
  for (std::size_t i = 1; i + 1 < n; ++i) rate[i] = -(smooth[i + 1] - smooth[i - 1]) / (r[i + 1] - r[i - 1]);
  // The peak must be interior to the searched bins [2, n-3]: the bins by the axis hold the fewest grains
  // and the smoothing reaches across the axis; a maximum on either end is no peak (NaN).
  if (n < 7) return NAN;
  std::size_t k = 2;
  for (std::size_t i = 3; i + 3 < n; ++i)
    if (rate[i] > rate[k]) k = i;
  if (k == 2 || k + 3 == n || !std::isfinite(rate[k])) return NAN;
  // vertex of the parabola through the peak and its neighbours (their actual spacing)
  const double x0 = r[k - 1], x1 = r[k], x2 = r[k + 1], y0 = rate[k - 1], y1 = rate[k], y2 = rate[k + 1];
  const double denom = (x0 - x1) * (x0 - x2) * (x1 - x2);
  const double A = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denom;
  const double B = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / denom;
  return A < 0.0 ? std::clamp(-B / (2.0 * A), x0, x2) : x1;
}

SurfaceFit fit_surface_profile(const std::vector<double>& r, const std::vector<double>& ratio,
                               const std::vector<double>& err, double rs) {
  // Start: the amplitude from the innermost points, R_c where the profile falls through half of it.
  double a0 = 0.0;
  int n0 = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] < 0.3 * rs && std::isfinite(ratio[i])) a0 += ratio[i], ++n0;
  a0 = n0 > 0 ? a0 / n0 : 1.0;
  double rc0 = rs;
  for (std::size_t i = 1; i < r.size(); ++i)
    if (std::isfinite(ratio[i - 1]) && std::isfinite(ratio[i]) && ratio[i - 1] >= 0.5 * a0 && ratio[i] < 0.5 * a0) {
      rc0 = r[i];
      break;
    }
  const Model model = [](double x, const std::vector<double>& p) {
    return 0.5 * p[0] * (1.0 + std::erf((p[1] - x) / std::max(std::fabs(p[2]), 1e-9)));
  };
  const FitResult f = fit_least_squares(model, r, ratio, fit_weights(err), {a0, rc0, 0.2 * rs});
  SurfaceFit out;
  out.amplitude = f.params[0];
  out.R_c = f.params[1];
  out.width = std::fabs(f.params[2]);
  out.amplitude_err = f.errors[0];
  out.R_c_err = f.errors[1];
  out.width_err = f.errors[2];
  out.chi2_per_dof = f.chi2_per_dof;
  out.converged = f.converged;
  return out;
}

AxialFit fit_axial_profile(const std::vector<double>& h, const std::vector<double>& ratio,
                           const std::vector<double>& err, double fill_height) {
  // Start: the offset from the top quarter, sigma where the profile is halfway down to it.
  double a0 = 0.0;
  int n0 = 0;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h[i] > 0.75 * fill_height && h[i] <= fill_height && std::isfinite(ratio[i])) a0 += ratio[i], ++n0;
  a0 = n0 > 0 ? std::clamp(a0 / n0, 0.0, 0.99) : 0.0;
  double s0 = 0.3 * fill_height;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (std::isfinite(ratio[i]) && ratio[i] < 0.5 * (1.0 + a0)) {
      s0 = std::max(h[i], 0.5) / std::sqrt(2.0 * std::log(2.0));
      break;
    }
  const Model model = [](double x, const std::vector<double>& p) {
    return p[0] + (1.0 - p[0]) * std::exp(-x * x / (2.0 * p[1] * p[1]));
  };
  const FitResult f = fit_least_squares(model, h, ratio, fit_weights(err), {a0, s0});
  AxialFit out;
  out.offset = f.params[0];
  out.sigma = std::fabs(f.params[1]);
  out.offset_err = f.errors[0];
  out.sigma_err = f.errors[1];
  out.chi2_per_dof = f.chi2_per_dof;
  out.converged = f.converged;
  return out;
}

}  // namespace dem::analysis
