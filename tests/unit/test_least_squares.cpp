// The least-squares fitter says when a fit fails: a well-posed fit converges to the known parameters with
// the textbook errors, and so does a minimum on a kink (the onset fit's H* on a data point); a fit cut
// off far from its minimum, one started on a plateau, one whose parameters only enter as a product or a
// sum, one with nearly dependent parameters and one with a non-finite start are all reported as not
// converged, each with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "analysis/least_squares.hpp"
#include "support/assert_close.hpp"

namespace dem {
namespace {

using analysis::FitResult;
using analysis::fit_least_squares;
using P = std::vector<double>;

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

struct Data {
  std::vector<double> x, y, e;
};

// y = f(x) + N(0, noise) on n points spread evenly over [a, b], all with error `noise` (or 0.01 for exact data).
template <class F>
Data sample(F f, double a, double b, int n, double noise, unsigned seed = 7) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Data d;
  for (int i = 0; i < n; ++i) {
    const double x = a + (b - a) * i / (n - 1);
    d.x.push_back(x), d.y.push_back(f(x) + noise * g(gen)), d.e.push_back(noise > 0 ? noise : 0.01);
  }
  return d;
}

const analysis::Model line = [](double x, const P& p) { return p[0] + p[1] * x; };
const analysis::Model decay = [](double x, const P& p) { return p[0] * std::exp(-x / p[1]) + p[2]; };

// A straight line has closed-form weighted least squares: with equal errors e, b = Sxy/Sxx,
// var(b) = e^2/Sxx, var(a) = e^2 (1/n + xbar^2/Sxx), each scaled by chi^2/dof as the header says.
TEST(LeastSquares, LineFitGivesTheClosedFormParametersAndErrors) {
  const Data d = sample([](double x) { return 1.5 - 0.7 * x; }, 0.0, 4.0, 25, 0.1);
  const FitResult f = fit_least_squares(line, d.x, d.y, d.e, {0.0, 0.0});
  ASSERT_TRUE(f.converged) << f.reason;
  EXPECT_TRUE(starts_with(f.reason, "converged: ")) << f.reason;
  const double n = static_cast<double>(d.x.size());
  double xbar = 0, ybar = 0;
  for (std::size_t i = 0; i < d.x.size(); ++i) xbar += d.x[i] / n, ybar += d.y[i] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < d.x.size(); ++i) sxx += (d.x[i] - xbar) * (d.x[i] - xbar), sxy += (d.x[i] - xbar) * (d.y[i] - ybar);
  const double b = sxy / sxx, a = ybar - b * xbar;
  double chi2 = 0;
  for (std::size_t i = 0; i < d.x.size(); ++i) chi2 += std::pow((d.y[i] - a - b * d.x[i]) / 0.1, 2);
  const double scale = chi2 / (n - 2);
  // The minimum is found to ~xtol (1.5e-8) of the parameters; the errors to round-off of the SVD.
  EXPECT_CLOSE_REL(f.params[0], a, 1e-7);
  EXPECT_CLOSE_REL(f.params[1], b, 1e-7);
  EXPECT_CLOSE_REL(f.chi2_per_dof, scale, 1e-7);
  EXPECT_CLOSE_REL(f.errors[1], std::sqrt(0.01 / sxx * scale), 1e-6);
  EXPECT_CLOSE_REL(f.errors[0], std::sqrt(0.01 * (1 / n + xbar * xbar / sxx) * scale), 1e-6);
}

// A nonlinear fit (exponential decay on a constant) from a rough start: the known parameters are
// recovered within 4 of its own errors, its chi^2/dof is that of honest errors, and on exact data
// (a zero-residual fit, where relative reduction tests see only round-off) it still converges, to 1e-8.
TEST(LeastSquares, NonlinearFitRecoversKnownParameters) {
  const P truth = {2.0, 1.5, 0.3};
  auto f_true = [&](double x) { return decay(x, truth); };
  const Data d = sample(f_true, 0.0, 8.0, 40, 0.01);
  const FitResult f = fit_least_squares(decay, d.x, d.y, d.e, {1.0, 1.0, 0.0});
  ASSERT_TRUE(f.converged) << f.reason;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(f.params[c], truth[c], 4 * f.errors[c]) << "parameter " << c;
    EXPECT_GT(f.errors[c], 0.0);
    EXPECT_LT(f.errors[c], 0.05) << "parameter " << c;
  }
  EXPECT_GT(f.chi2_per_dof, 0.5);
  EXPECT_LT(f.chi2_per_dof, 1.6);

  const Data exact = sample(f_true, 0.0, 8.0, 40, 0.0);
  const FitResult g = fit_least_squares(decay, exact.x, exact.y, exact.e, {1.0, 1.0, 0.0});
  ASSERT_TRUE(g.converged) << g.reason;
  for (int c = 0; c < 3; ++c) EXPECT_CLOSE_REL(g.params[c], truth[c], 1e-8);
}

// Two iterations from far away do not reach the minimum: not converged, "max iterations". The same
// start with the default budget converges, so it is the cap that stops it.
TEST(LeastSquares, AnIterationCapFarFromTheMinimumIsNotConverged) {
  const Data d = sample([](double x) { return decay(x, {2.0, 1.5, 0.3}); }, 0.0, 8.0, 40, 0.01);
  const FitResult cut = fit_least_squares(decay, d.x, d.y, d.e, {0.5, 10.0, 0.0}, 2);
  EXPECT_FALSE(cut.converged);
  EXPECT_EQ(cut.reason, "max iterations");
  EXPECT_EQ(cut.iterations, 2);
  const FitResult full = fit_least_squares(decay, d.x, d.y, d.e, {0.5, 10.0, 0.0});
  EXPECT_TRUE(full.converged) << full.reason;
  EXPECT_NEAR(full.params[1], 1.5, 4 * full.errors[1]);
}

// The onset model a = min(1, exp(-(h - H*)/lambda)) started with H* above every point: the model is 1
// there whatever the parameters, the gradient is exactly zero, and no step can lead anywhere. Not a
// minimum: stuck, with the start returned.
TEST(LeastSquares, AStartOnAPlateauIsStuckNotConverged) {
  const analysis::Model onset = [](double h, const P& p) { return std::min(1.0, std::exp(-(h - p[0]) / p[1])); };
  const Data d = sample([&](double h) { return onset(h, {0.62, 0.35}); }, 0.5, 1.2, 8, 0.01);
  const FitResult f = fit_least_squares(onset, d.x, d.y, d.e, {5.0, 0.3});
  EXPECT_FALSE(f.converged);
  EXPECT_TRUE(starts_with(f.reason, "stuck: zero gradient")) << f.reason;
  EXPECT_EQ(f.params, (P{5.0, 0.3}));
  // The same model from a start on its slope converges (the plateau, not the model, is the problem).
  const FitResult g = fit_least_squares(onset, d.x, d.y, d.e, {0.5, 0.3});
  EXPECT_TRUE(g.converged) << g.reason;
}

// f = |p| x on data y = -x: chi^2 = (1 + |p|)^2 sum x^2 / e^2 has its minimum on the kink at p = 0,
// where every Gauss-Newton step overshoots to the other side. The trust region shrinks onto the kink
// and the linearised model there still promises to remove most of chi^2, but chi^2 itself rises every
// way it is probed: a minimum, reported as one, on a kink.
TEST(LeastSquares, AMinimumOnAKinkIsConvergedAndSaysSo) {
  const analysis::Model kink = [](double x, const P& p) { return std::fabs(p[0]) * x; };
  const Data d = sample([](double x) { return -x; }, 0.1, 2.0, 12, 0.0);
  const FitResult f = fit_least_squares(kink, d.x, d.y, d.e, {1.0});
  EXPECT_TRUE(f.converged) << f.reason;
  EXPECT_TRUE(starts_with(f.reason, "converged: kink")) << f.reason;
  EXPECT_LT(std::fabs(f.params[0]), 1e-6);
}

// The onset model on offsets from H* = 0.6, lambda = 0.35 at H = 0.3 ... 1.1, the one at H = 0.6 raised
// to 1.02 (above anything the model reaches): chi^2 rises linearly for H* < 0.6 (that point falls off
// the plateau) and quadratically above, so the minimum sits on the kink at the data point, H* = 0.6.
// This is the onset fit's own case (H* on a fill height); it converges there, as it did before.
TEST(LeastSquares, TheOnsetFitWithHStarOnADataPointConvergesOnTheKink) {
  const analysis::Model onset = [](double h, const P& p) { return std::min(1.0, std::exp(-(h - p[0]) / p[1])); };
  Data d = sample([&](double h) { return onset(h, {0.6, 0.35}); }, 0.3, 1.1, 9, 0.0);
  ASSERT_NEAR(d.x[3], 0.6, 1e-12);
  d.y[3] = 1.02;
  const FitResult f = fit_least_squares(onset, d.x, d.y, d.e, {0.5, 0.3});
  EXPECT_TRUE(f.converged) << f.reason;
  EXPECT_TRUE(starts_with(f.reason, "converged: kink")) << f.reason;
  EXPECT_NEAR(f.params[0], 0.6, 1e-6);
  EXPECT_NEAR(f.params[1], 0.35, 1e-6);
  EXPECT_TRUE(std::isfinite(f.errors[0]) && f.errors[0] > 0.0);
}

// y = p0 p1 x: only the product is determined. Not converged, both parameters named, both errors NaN;
// the product itself is the slope of the data.
TEST(LeastSquares, AProductOfParametersIsRankDeficient) {
  const Data d = sample([](double x) { return 3.0 * x; }, 0.0, 2.0, 15, 0.01);
  const FitResult f = fit_least_squares([](double x, const P& p) { return p[0] * p[1] * x; }, d.x, d.y, d.e, {1.0, 2.0});
  EXPECT_FALSE(f.converged);
  EXPECT_EQ(f.reason, "rank deficient: parameters 0, 1");
  EXPECT_TRUE(std::isnan(f.errors[0]));
  EXPECT_TRUE(std::isnan(f.errors[1]));
  EXPECT_NEAR(f.params[0] * f.params[1], 3.0, 0.01);
}

// y = p0 + p1 + p2 x: p0 and p1 are not determined (only their sum is), p2 is, with the error of the
// two-parameter line (times sqrt(18/17): chi^2/dof still counts the three parameters, dof = 20 - 3); a
// parameter the model ignores is named alone.
TEST(LeastSquares, ASumOfParametersIsRankDeficientAndTheRestKeepTheirErrors) {
  const Data d = sample([](double x) { return 1.0 + 0.5 * x; }, 0.0, 3.0, 20, 0.05);
  const FitResult f = fit_least_squares([](double x, const P& p) { return p[0] + p[1] + p[2] * x; }, d.x, d.y, d.e, {0.2, 0.3, 0.0});
  EXPECT_FALSE(f.converged);
  EXPECT_EQ(f.reason, "rank deficient: parameters 0, 1");
  EXPECT_TRUE(std::isnan(f.errors[0]));
  EXPECT_TRUE(std::isnan(f.errors[1]));
  const FitResult two = fit_least_squares(line, d.x, d.y, d.e, {0.0, 0.0});
  ASSERT_TRUE(two.converged) << two.reason;
  EXPECT_CLOSE_REL(f.params[0] + f.params[1], two.params[0], 1e-6);
  EXPECT_CLOSE_REL(f.params[2], two.params[1], 1e-6);
  const double dof_ratio = std::sqrt(18.0 / 17.0);
  EXPECT_CLOSE_REL(f.errors[2], two.errors[1] * dof_ratio, 1e-6);

  const FitResult ignored = fit_least_squares([](double x, const P& p) { return p[0] + p[1] * x; }, d.x, d.y, d.e, {0.0, 0.0, 7.0});
  EXPECT_FALSE(ignored.converged);
  EXPECT_EQ(ignored.reason, "rank deficient: parameter 2");
  EXPECT_CLOSE_REL(ignored.errors[1], two.errors[1] * dof_ratio, 1e-6);
  EXPECT_TRUE(std::isnan(ignored.errors[2]));
}

// y = p0 x + p1 (x + eps x^2) on [0, 1]: the two columns differ by eps x^2, and the condition number of
// the unit-column Jacobian is ~10/eps. eps = 1e-5 (condition ~1e6, above the 1e4 limit, below the
// rank limit of 1e8) is ill-conditioned; eps = 0.5 is the same fit, well-posed.
TEST(LeastSquares, NearlyDependentParametersAreIllConditioned) {
  auto model = [](double eps) {
    return analysis::Model([eps](double x, const P& p) { return p[0] * x + p[1] * (x + eps * x * x); });
  };
  for (const double eps : {1e-5, 0.5}) {
    const Data d = sample([&](double x) { return model(eps)(x, {1.0, 2.0}); }, 0.0, 1.0, 20, 0.01);
    const FitResult f = fit_least_squares(model(eps), d.x, d.y, d.e, {0.0, 0.0});
    if (eps < 1e-3) {
      EXPECT_FALSE(f.converged);
      EXPECT_TRUE(starts_with(f.reason, "ill-conditioned: condition number ")) << f.reason;
      EXPECT_TRUE(std::isfinite(f.errors[0]) && std::isfinite(f.errors[1])) << "determined, poorly: large finite errors";
    } else {
      EXPECT_TRUE(f.converged) << f.reason;
      EXPECT_NEAR(f.params[1], 2.0, 4 * f.errors[1]);
    }
  }
}

TEST(LeastSquares, ANonFiniteStartIsStuck) {
  const Data d = sample([](double x) { return x; }, 0.0, 1.0, 5, 0.01);
  const FitResult f = fit_least_squares([](double x, const P& p) { return std::log(p[0]) * x; }, d.x, d.y, d.e, {-1.0});
  EXPECT_FALSE(f.converged);
  EXPECT_EQ(f.reason, "stuck: non-finite model at the start");
}

}  // namespace
}  // namespace dem
