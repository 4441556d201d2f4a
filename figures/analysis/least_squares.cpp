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
//    kink, a model the central differences misjudge), so "step below xtol" may be stuck. A stop on
//    one of its tests counts as converged only if the best linearised (Gauss-Newton) step from there
//    would lower chi^2 by less than kStationary of chi^2/dof (a move of 1e-3 of the errors), or the
//    model reproduces the data to round-off (a zero-residual fit, where relative tests are noise).
//    Otherwise chi^2 itself is probed around the point: a move that lowers it is taken and the
//    minimiser restarted from there; if none does, the point is a minimum on a kink.
//  - It returns parameters, not whether the data determine them: the covariance comes from an SVD of
//    the weighted Jacobian with its columns scaled to unit norm (so units do not count), which gives
//    the rank and the condition number.
constexpr double kFtol = 1.4901161193847656e-08;  // sqrt(DBL_EPSILON), MINPACK's advised ftol and xtol
constexpr double kXtol = kFtol;
constexpr double kGtol = 1e-10;       // cosine of the angle between the residuals and any Jacobian column
constexpr double kStationary = 1e-6;  // chi^2 reduction, in units of chi^2/dof, a step may still promise
constexpr double kExactFit = 1e-10;   // |r| below this of |y / sigma|: the model reproduces the data
// Central differences with h = 1e-6 max(1, |p|) carry a relative error of ~1e-10 (round-off eps/h), so
// singular values below 1e-8 of the largest cannot be told from zero: rank deficient.
constexpr double kRankTol = 1e-8;
// Above a condition number of 1e4 of the scaled Jacobian the data determine only a combination of the
// parameters (two of them correlated to within 2e-8 of 1), each alone 1e4 times worse: ill-conditioned.
// The figures' fits sit far below: 1.3 to 15 on 300 synthetic erf, gaussian and onset profiles each,
// while an axial gaussian drifting to sigma >> H (only (1 - a)/sigma^2 determined) reaches 3e5.
constexpr double kMaxCondition = 1e4;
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
  auto finish_bad = [&](std::string why) {
    out.params.assign(p.data(), p.data() + k);
    out.errors.assign(start.size(), nan);
    out.chi2_per_dof = r.squaredNorm() / dof;
    out.converged = false;
    out.reason = std::move(why);
    return out;
  };
  if (!r.allFinite()) return finish_bad("stuck: non-finite model at the start");

  using namespace Eigen::LevenbergMarquardtSpace;
  Status status = Running;
  bool kink = false;
  int restarts = 0;
  // At the point where the minimiser stopped: the weighted Jacobian with unit-norm columns and its SVD.
  Eigen::MatrixXd J;
  Eigen::VectorXd scale(k);
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  Eigen::Index rank = 0;
  double chi2 = 0.0, unit = 0.0, promised = 0.0;
  for (;;) {
    Eigen::LevenbergMarquardt<Residuals> lm(residuals);
    lm.setFtol(kFtol);
    lm.setXtol(kXtol);
    lm.setGtol(kGtol);
    // A backstop only: the iterations are counted below. 40 trial steps per Jacobian is far more than
    // the trust region needs (it divides the radius by >= 10 per failed trial).
    lm.setMaxfev(40 * static_cast<Eigen::Index>(std::max(max_iterations, 1)) + 1);
    if (lm.minimizeInit(p) == ImproperInputParameters) return finish_bad(stop_reason(ImproperInputParameters));
    status = Running;
    while (out.iterations < max_iterations && status == Running) {
      status = lm.minimizeOneStep(p);
      ++out.iterations;
    }

    residuals(p, r);
    if (!r.allFinite() || residuals.df(p, J) != 0) return finish_bad("stuck: non-finite residuals or Jacobian at the fit's point");
    chi2 = r.squaredNorm();
    unit = std::max(chi2 / dof, 1e-300);  // chi^2/dof: what the errors are scaled by
    for (Eigen::Index c = 0; c < k; ++c) {
      scale[c] = J.col(c).norm();
      if (scale[c] > 0.0) J.col(c) /= scale[c];
    }
    svd.compute(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();  // decreasing
    rank = 0;
    while (rank < k && s[rank] > kRankTol * s[0]) ++rank;
    // What the best linearised step would still take off chi^2 (the residuals' projection on the
    // Jacobian's range), in units of chi^2/dof: its square root is that step's length in errors.
    const Eigen::VectorXd ur = svd.matrixU().leftCols(rank).transpose() * r;
    promised = ur.squaredNorm();
    const bool exact = chi2 <= kExactFit * kExactFit * data2;
    if (rank < k || s[0] > kMaxCondition * s[k - 1] || !converged_status(status) || exact || promised <= kStationary * unit) break;

    // The trust region collapsed though the linearised model promises more: chi^2 has a kink here
    // (the onset model's min(1, ...) with H* on a data point: a step across it fails, so the other
    // parameters stop too), or the Jacobian misleads. Ask chi^2 itself, along each parameter (0.1 to
    // 1e-4 of its error, both ways) and along the Gauss-Newton step (1 to 1e-6 of it): the best move
    // that lowers it by more than the test above allows is taken and the minimiser restarted from
    // there; if none does, this is a minimum, on a kink.
    const Eigen::VectorXd gn = -(svd.matrixV().leftCols(rank) * ur.cwiseQuotient(s.head(rank))).cwiseQuotient(scale);
    const Eigen::VectorXd err = (svd.matrixV() * s.cwiseInverse().asDiagonal()).rowwise().norm().cwiseQuotient(scale) * std::sqrt(unit);
    Eigen::VectorXd best = p;
    double best_chi2 = chi2 - kStationary * unit;
    auto probe = [&](const Eigen::VectorXd& q) {
      Eigen::VectorXd rq;
      residuals(q, rq);
      if (rq.allFinite() && rq.squaredNorm() < best_chi2) best = q, best_chi2 = rq.squaredNorm();
    };
    for (Eigen::Index c = 0; c < k; ++c)
      for (const double f : {1e-1, -1e-1, 1e-2, -1e-2, 1e-3, -1e-3, 1e-4, -1e-4}) {
        Eigen::VectorXd q = p;
        q[c] += f * err[c];
        probe(q);
      }
    for (const double t : {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) probe(p + t * gn);
    if (best == p) {
      kink = true;
      break;
    }
    p = best;  // and restart (with what is left of max_iterations: at least one Jacobian each time)
    ++restarts;
  }

  out.params.assign(p.data(), p.data() + k);
  out.chi2_per_dof = chi2 / dof;
  out.errors.assign(start.size(), nan);
  // Covariance (J^T J)^-1 chi^2/dof from the SVD, over the determined directions; NaN errors for the
  // parameters that reach into the null space.
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::MatrixXd& V = svd.matrixV();
  std::vector<Eigen::Index> undetermined;
  for (Eigen::Index c = 0; c < k; ++c) {
    const double null2 = rank < k ? V.row(c).tail(k - rank).squaredNorm() : 0.0;
    if (null2 > kNullComponent * kNullComponent || scale[c] == 0.0) {
      undetermined.push_back(c);
      continue;
    }
    double var = 0.0;
    for (Eigen::Index j = 0; j < rank; ++j) var += V(c, j) * V(c, j) / (s[j] * s[j]);
    out.errors[c] = std::sqrt(var * unit) / scale[c];
  }

  if (rank == 0) {
    out.reason = "stuck: zero gradient (the model is flat in every parameter here)";
  } else if (!undetermined.empty()) {
    out.reason = undetermined.size() == 1 ? "rank deficient: parameter " : "rank deficient: parameters ";
    for (std::size_t i = 0; i < undetermined.size(); ++i) out.reason += (i ? ", " : "") + std::to_string(undetermined[i]);
  } else if (s[0] > kMaxCondition * s[k - 1]) {
    out.reason = "ill-conditioned: condition number " + format("%.1e", s[0] / s[k - 1]);
  } else if (!converged_status(status)) {
    out.reason = stop_reason(status);
    if (restarts > 0) out.reason += " (" + std::to_string(restarts) + " restarts where the trust region had collapsed)";
  } else if (kink) {
    out.reason = "converged: kink (chi^2 rises every way; the linearised model promises " + format("%.1e", promised / unit) +
                 " of chi^2/dof)";
    out.converged = true;
  } else {
    out.reason = stop_reason(status);
    out.converged = true;
  }
  return out;
}

}  // namespace dem::analysis
