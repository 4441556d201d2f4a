#include "analysis/least_squares.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace dem::analysis {

namespace {

// Eigen's LevenbergMarquardt (unsupported/, shipped by libeigen3-dev) is MINPACK's lmder: a trust region
// on the scaled step, the LM parameter from a column-pivoted QR of the Jacobian (so it steps sensibly
// even when the Jacobian is rank deficient), and a status saying which test stopped it. It is driven one
// outer iteration at a time here so that max_iterations counts Jacobians, as before. Two things it
// does not do are added after it stops:
//  - MINPACK's step test is on the trust radius, which also shrinks when every trial step fails (a
//    kink, a model the central differences misjudge): "step below xtol" is then stuck, not converged.
//    So a stop on any of its tests counts as converged only if the best linearised (Gauss-Newton) step
//    from the final point would lower chi^2 by less than kStationary of itself, or the model reproduces
//    the data to round-off (a zero-residual fit, where relative tests are noise).
//  - It returns parameters, not whether the data determine them: the covariance comes from an SVD of
//    the weighted Jacobian with its columns scaled to unit norm (so units do not count), which gives
//    the rank and the condition number.
constexpr double kFtol = 1.4901161193847656e-08;  // sqrt(DBL_EPSILON), MINPACK's advised ftol and xtol
constexpr double kXtol = kFtol;
constexpr double kGtol = 1e-10;       // cosine of the angle between the residuals and any Jacobian column
constexpr double kStationary = 1e-6;  // relative chi^2 reduction the Gauss-Newton step may still promise
constexpr double kExactFit = 1e-10;   // |r| below this of |y / sigma|: the model reproduces the data
// Central differences with h = 1e-6 max(1, |p|) carry a relative error of ~1e-10 (round-off eps/h), so
// singular values below 1e-8 of the largest cannot be told from zero: rank deficient.
constexpr double kRankTol = 1e-8;
// Above a condition number of 1e6 of the scaled Jacobian (1e12 of the normal matrix) the data determine
// only a combination of the parameters to better than 1e-6, and the covariance carries the Jacobian's
// own error times 1e6: ill-conditioned.
constexpr double kMaxCondition = 1e6;
// A parameter whose unit vector has a component above this in the null space is not determined.
constexpr double kNullComponent = 1e-4;

// The weighted residuals r = (y - f) / sigma of the usable points and their Jacobian d r / d p, in the
// form Eigen's LevenbergMarquardt minimises |r|^2 over.
struct Residuals : Eigen::DenseFunctor<double> {
  Residuals(const Model& model, std::vector<double> x, std::vector<double> y, std::vector<double> s, int k)
      : Eigen::DenseFunctor<double>(k, static_cast<int>(x.size())), model(model), x(std::move(x)), y(std::move(y)), s(std::move(s)) {}

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    const std::vector<double> q(p.data(), p.data() + p.size());
    r.resize(static_cast<Eigen::Index>(x.size()));
    for (std::size_t j = 0; j < x.size(); ++j) r[static_cast<Eigen::Index>(j)] = (y[j] - model(x[j], q)) / s[j];
    return 0;  // a non-finite trial |r| fails the reduction test, so that step is refused
  }
  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& J) const {
    J.resize(static_cast<Eigen::Index>(x.size()), p.size());
    Eigen::VectorXd up, down;
    for (Eigen::Index c = 0; c < p.size(); ++c) {
      const double h = 1e-6 * std::max(1.0, std::fabs(p[c]));
      Eigen::VectorXd pu = p, pd = p;
      pu[c] += h;
      pd[c] -= h;
      (*this)(pu, up);
      (*this)(pd, down);
      J.col(c) = (up - down) / (2.0 * h);
    }
    return J.allFinite() ? 0 : -1;  // -1: Eigen stops with UserAsked
  }

  const Model& model;
  std::vector<double> x, y, s;
};

std::string stop_reason(Eigen::LevenbergMarquardtSpace::Status status) {
  using namespace Eigen::LevenbergMarquardtSpace;
  switch (status) {
    case RelativeReductionTooSmall: return "converged: chi^2 reduction";
    case RelativeErrorTooSmall:
    case RelativeErrorAndReductionTooSmall: return "converged: step";
    case CosinusTooSmall: return "converged: gradient";
    case Running:
    case TooManyFunctionEvaluation: return "max iterations";
    case FtolTooSmall:
    case XtolTooSmall:
    case GtolTooSmall: return "stuck: no further reduction possible at machine precision";
    case UserAsked: return "stuck: non-finite Jacobian";
    default: return "stuck: improper input or numerical issue in the QR";
  }
}

bool converged_status(Eigen::LevenbergMarquardtSpace::Status status) {
  using namespace Eigen::LevenbergMarquardtSpace;
  return status == RelativeReductionTooSmall || status == RelativeErrorTooSmall ||
         status == RelativeErrorAndReductionTooSmall || status == CosinusTooSmall;
}

std::string format(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

FitResult fit_least_squares(const Model& model, const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<double>& sigma, std::vector<double> start, int max_iterations) {
  std::vector<double> ux, uy, us;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(sigma[i]) && sigma[i] > 0.0)
      ux.push_back(x[i]), uy.push_back(y[i]), us.push_back(sigma[i]);
  const auto n = static_cast<Eigen::Index>(ux.size()), k = static_cast<Eigen::Index>(start.size());
  if (n <= k) throw std::invalid_argument("fit_least_squares: fewer usable points than parameters + 1");
  double data2 = 0.0;  // |y / sigma|^2, the scale of an exact fit's round-off
  for (Eigen::Index j = 0; j < n; ++j) data2 += (uy[j] / us[j]) * (uy[j] / us[j]);

  Residuals residuals(model, std::move(ux), std::move(uy), std::move(us), static_cast<int>(k));
  Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(start.data(), k);
  Eigen::VectorXd r;
  residuals(p, r);

  FitResult out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double dof = static_cast<double>(n - k);
  out.errors.assign(start.size(), nan);
  auto finish_bad = [&](std::string why) {
    out.params.assign(p.data(), p.data() + k);
    out.chi2_per_dof = r.squaredNorm() / dof;
    out.converged = false;
    out.reason = std::move(why);
    return out;
  };
  if (!r.allFinite()) return finish_bad("stuck: non-finite model at the start");

  using Status = Eigen::LevenbergMarquardtSpace::Status;
  Eigen::LevenbergMarquardt<Residuals> lm(residuals);
  lm.setFtol(kFtol);
  lm.setXtol(kXtol);
  lm.setGtol(kGtol);
  // A backstop only: the iterations are counted below. 40 trial steps per Jacobian is far more than
  // the trust region needs (it divides the radius by >= 10 per failed trial).
  lm.setMaxfev(40 * static_cast<Eigen::Index>(std::max(max_iterations, 1)) + 1);
  Status status = lm.minimizeInit(p);
  if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters) return finish_bad(stop_reason(status));
  status = Eigen::LevenbergMarquardtSpace::Running;
  while (out.iterations < max_iterations && status == Eigen::LevenbergMarquardtSpace::Running) {
    status = lm.minimizeOneStep(p);
    ++out.iterations;
  }

  // The final point: residuals, Jacobian, and its SVD with unit-norm columns.
  residuals(p, r);
  Eigen::MatrixXd J;
  if (!r.allFinite() || residuals.df(p, J) != 0) return finish_bad("stuck: non-finite residuals or Jacobian at the fit's point");
  out.params.assign(p.data(), p.data() + k);
  const double chi2 = r.squaredNorm();
  out.chi2_per_dof = chi2 / dof;
  Eigen::VectorXd scale(k);
  for (Eigen::Index c = 0; c < k; ++c) {
    scale[c] = J.col(c).norm();
    if (scale[c] > 0.0) J.col(c) /= scale[c];
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();  // decreasing
  const Eigen::MatrixXd& V = svd.matrixV();
  Eigen::Index rank = 0;
  while (rank < k && s[rank] > kRankTol * s[0]) ++rank;
  const double condition = s[k - 1] > 0.0 ? s[0] / s[k - 1] : INFINITY;

  // Covariance (J^T J)^-1 chi^2/dof from the SVD, over the determined directions; NaN errors for the
  // parameters that reach into the null space.
  std::vector<Eigen::Index> undetermined;
  for (Eigen::Index c = 0; c < k; ++c) {
    const double null2 = rank < k ? V.row(c).tail(k - rank).squaredNorm() : 0.0;
    if (null2 > kNullComponent * kNullComponent || scale[c] == 0.0) {
      undetermined.push_back(c);
      continue;
    }
    double var = 0.0;
    for (Eigen::Index j = 0; j < rank; ++j) var += V(c, j) * V(c, j) / (s[j] * s[j]);
    out.errors[c] = std::sqrt(var * std::max(out.chi2_per_dof, 1e-300)) / scale[c];
  }
  // What the best linearised step would still take off chi^2 (its projection on the Jacobian's range).
  const double promised = rank > 0 ? (svd.matrixU().leftCols(rank).transpose() * r).squaredNorm() : 0.0;
  const bool exact = chi2 <= kExactFit * kExactFit * data2;
  const bool stationary = exact || promised <= kStationary * chi2;

  if (rank == 0) {
    out.reason = "stuck: zero gradient (the model is flat in every parameter here)";
  } else if (!undetermined.empty()) {
    out.reason = undetermined.size() == 1 ? "rank deficient: parameter " : "rank deficient: parameters ";
    for (std::size_t i = 0; i < undetermined.size(); ++i) out.reason += (i ? ", " : "") + std::to_string(undetermined[i]);
  } else if (condition > kMaxCondition) {
    out.reason = "ill-conditioned: condition number " + format("%.1e", condition);
  } else if (!converged_status(status)) {
    out.reason = stop_reason(status);
  } else if (!stationary) {
    out.reason = "stuck: the step shrank below xtol while the linearised model still promises a chi^2 reduction of " +
                 format("%.1e", promised / chi2) + " of it";
  } else {
    out.reason = stop_reason(status);
    out.converged = true;
  }
  return out;
}

}  // namespace dem::analysis
