#include "analysis/least_squares.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace dem::analysis {

FitResult fit_least_squares(const Model& model, const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& sigma, std::vector<double> p, int max_iterations) {
  std::vector<std::size_t> use;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(sigma[i]) && sigma[i] > 0.0) use.push_back(i);
  const auto n = static_cast<Eigen::Index>(use.size()), k = static_cast<Eigen::Index>(p.size());
  if (n <= k) throw std::invalid_argument("fit_least_squares: fewer usable points than parameters + 1");

  auto residuals = [&](const std::vector<double>& q) {
    Eigen::VectorXd r(n);
    for (Eigen::Index j = 0; j < n; ++j) r[j] = (y[use[j]] - model(x[use[j]], q)) / sigma[use[j]];
    return r;
  };
  auto jacobian = [&](const std::vector<double>& q) {
    Eigen::MatrixXd J(n, k);
    for (Eigen::Index c = 0; c < k; ++c) {
      const double h = 1e-6 * std::max(1.0, std::fabs(q[c]));
      auto up = q, down = q;
      up[c] += h;
      down[c] -= h;
      J.col(c) = (residuals(up) - residuals(down)) / (2.0 * h);
    }
    return J;
  };

  FitResult out;
  double lambda = 1e-3;
  Eigen::VectorXd r = residuals(p);
  double chi2 = r.squaredNorm();
  for (out.iterations = 0; out.iterations < max_iterations; ++out.iterations) {
    const Eigen::MatrixXd J = jacobian(p);
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    while (lambda < 1e12) {
      Eigen::MatrixXd damped = A;
      damped.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
      // residuals are y - f, so the step on p is +(J^T J + lambda D)^-1 (-J^T r) with J = d r / d p
      const Eigen::VectorXd step = damped.ldlt().solve(-g);
      std::vector<double> trial = p;
      for (Eigen::Index c = 0; c < k; ++c) trial[c] += step[c];
      const Eigen::VectorXd rt = residuals(trial);
      const double chi2_t = rt.allFinite() ? rt.squaredNorm() : INFINITY;
      if (chi2_t < chi2) {
        const double gain = chi2 - chi2_t;
        p = trial, r = rt, chi2 = chi2_t;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
        if (gain <= 1e-12 * std::max(chi2, 1e-300)) out.converged = true;
        break;
      }
      lambda *= 10.0;
    }
    if (!improved) out.converged = true;  // no downhill step left: at the minimum (to round-off)
    if (out.converged) break;
  }
  const Eigen::MatrixXd J = jacobian(p);
  const double dof = static_cast<double>(n - k);
  out.chi2_per_dof = chi2 / dof;
  const Eigen::MatrixXd cov = (J.transpose() * J).inverse() * std::max(out.chi2_per_dof, 1e-300);
  out.params = p;
  for (Eigen::Index c = 0; c < k; ++c) out.errors.push_back(std::sqrt(std::max(cov(c, c), 0.0)));
  return out;
}

}  // namespace dem::analysis
