// A straight line fitted by weighted least squares, y = a + b x with weights 1/err^2: the finite-size
// model of the accuracy study (x = 1/R_s, a the value of an infinite cell) and any other linear
// extrapolation. Numerics only.
#pragma once

#include <cstddef>
#include <vector>

namespace dem::analysis {

struct LineFit {
  double a = 0.0, b = 0.0;          // intercept, slope
  double a_err = 0.0, b_err = 0.0;  // standard errors
  double cov_ab = 0.0;
  double chi2_per_dof = 0.0;        // NaN with two points (the line is exact)
  std::size_t points = 0;
  bool ok = false;                  // false with fewer than two usable points (finite y, err > 0)
  bool scaled = false;              // the errors were scaled by sqrt(chi2/dof) > 1

  double at(double x) const { return a + b * x; }
  double error_at(double x) const;  // standard error of a + b x (with the covariance)
};

// The errors come from the weights, scaled by sqrt(chi2/dof) when that exceeds 1 (the points scatter more
// than their errors say), so an extrapolation is never more certain than the points allow.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& err);

}  // namespace dem::analysis
