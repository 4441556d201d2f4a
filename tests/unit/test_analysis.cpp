// The figures' numerics: the fits recover known parameters from synthetic profiles (with noise, within
// their stated errors), and the Unger minimum-dissipation solver meets its closed-form small-H limit,
// is a true local minimum of the discretised functional, converges with the discretisation, and jumps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "analysis/ensemble.hpp"
#include "analysis/line_fit.hpp"
#include "analysis/pareto.hpp"
#include "analysis/onset_fit.hpp"
#include "analysis/profile_fits.hpp"
#include "analysis/shear_band_theory.hpp"
#include "support/assert_close.hpp"

namespace dem {
namespace {

using namespace analysis;

TEST(ProfileFits, ErfFitRecoversAmplitudeCentreAndWidthWithinItsErrors) {
  std::mt19937_64 gen(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  const double A = 0.8, Rc = 8.3, W = 2.1;
  std::vector<double> r, y, e;
  for (double x = 0.25; x < 13.0; x += 0.5) {
    r.push_back(x);
    y.push_back(0.5 * A * (1.0 + std::erf((Rc - x) / W)) + noise(gen));
    e.push_back(0.02);
  }
  const SurfaceFit f = fit_surface_profile(r, y, e, 10.0);
  EXPECT_TRUE(f.converged);
  // 3 sigma of the fit's own error (the floor of 1% of Omega is below the noise, so errors are honest)
  EXPECT_NEAR(f.amplitude, A, 3 * f.amplitude_err);
  EXPECT_NEAR(f.R_c, Rc, 3 * f.R_c_err);
  EXPECT_NEAR(f.width, W, 3 * f.width_err);
  EXPECT_LT(f.R_c_err, 0.1);
  EXPECT_NEAR(f.chi2_per_dof, 1.0, 0.6);
}

TEST(ProfileFits, GaussianFitRecoversOffsetAndWidth) {
  std::mt19937_64 gen(5);
  std::normal_distribution<double> noise(0.0, 0.01);
  const double a = 0.3, sigma = 3.0, H = 10.0;
  std::vector<double> h, y, e;
  for (double x = 0.25; x < H; x += 0.5) {
    h.push_back(x);
    y.push_back(a + (1 - a) * std::exp(-x * x / (2 * sigma * sigma)) + noise(gen));
    e.push_back(0.01);
  }
  const AxialFit f = fit_axial_profile(h, y, e, H);
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.offset, a, 3 * f.offset_err + 1e-3);
  EXPECT_NEAR(f.sigma, sigma, 3 * f.sigma_err + 1e-3);
}

TEST(ProfileFits, MaxShearRadiusFindsTheSteepestPointOfAnErf) {
  // The erf's steepest point is its centre; a bin grid off the centre still resolves it to ~1% of a bin.
  std::vector<double> r, y;
  for (double x = 0.25; x < 13.0; x += 0.5) r.push_back(x), y.push_back(0.5 * (1.0 + std::erf((8.37 - x) / 2.0)));
  EXPECT_NEAR(max_shear_radius(r, y), 8.37, 0.05);
  EXPECT_TRUE(std::isnan(max_shear_radius({1, 2, 3}, {1, 0.5, 0})));
  // a profile steepest at the axis has no interior peak
  std::vector<double> y2;
  for (const double x : r) y2.push_back(std::exp(-x));
  EXPECT_TRUE(std::isnan(max_shear_radius(r, y2)));
}

TEST(ProfileFits, TooFewPointsIsAnErrorNotANumber) {
  EXPECT_THROW(fit_least_squares([](double x, const std::vector<double>& p) { return p[0] * x; }, {1.0}, {2.0}, {0.1}, {1.0}),
               std::invalid_argument);
}

TEST(Fenistein, ClosedForm) {
  EXPECT_DOUBLE_EQ(fenistein_rc(0.4), 1.0 - std::pow(0.4, 2.5));
  EXPECT_DOUBLE_EQ(fenistein_rc(0.0), 1.0);
  EXPECT_DOUBLE_EQ(fenistein_rc(1.2), 0.0);
}

TEST(UngerModel, SmallHeightsMeetTheLinearisedSolution) {
  // Linearised Euler-Lagrange equation: r(z) = 1 - (H^2 - (H - z)^2)/2, so 1 - R_c = H^2/2 (+ O(H^4)).
  for (const double h : {0.05, 0.1, 0.15}) {
    const UngerPrediction u = unger_band(h);
    ASSERT_TRUE(u.best.reaches_surface) << h;
    const double want = 0.5 * h * h;
    std::printf("[measured] Unger H = %.2f: 1 - R_c = %.6f, linearised H^2/2 = %.6f\n", h, 1 - u.rc_over_rs, want);
    EXPECT_NEAR(1.0 - u.rc_over_rs, want, 0.05 * want + 2.0 * h * h * h * h) << h;
  }
}

TEST(UngerModel, TheSolutionIsALocalMinimumOfTheDiscreteFunctional) {
  const UngerPrediction u = unger_band(0.5);
  ASSERT_TRUE(u.has_open);
  const BandPath& p = u.best_open;
  EXPECT_NEAR(band_cost(p.r, p.z, 0.5), p.cost, 1e-12);
  // Smooth bumps of either sign, anywhere along the band, cost more.
  for (const double amp : {1e-3, -1e-3, 1e-2, -1e-2})
    for (const double centre : {0.2, 0.5, 0.8}) {
      std::vector<double> r = p.r;
      for (std::size_t i = 1; i < r.size(); ++i) {
        const double s = p.z[i] / 0.5 - centre;
        r[i] += amp * std::exp(-s * s / 0.02);
      }
      EXPECT_GT(band_cost(r, p.z, 0.5), p.cost) << amp << " " << centre;
    }
}

TEST(UngerModel, ConvergesWithTheDiscretisation) {
  for (const double h : {0.3, 0.6}) {
    const double coarse = unger_band(h, 200).rc_over_rs, fine = unger_band(h, 800).rc_over_rs;
    std::printf("[measured] Unger H = %.1f: R_c = %.6f (200 nodes), %.6f (800 nodes)\n", h, coarse, fine);
    EXPECT_NEAR(coarse, fine, 1e-3);
  }
}

TEST(UngerModel, JumpsFromOpenBandsToDomesNearSevenTenths) {
  // Unger et al. (2004): the surface band disappears discontinuously near H = 0.7 R_s.
  double last_open = 0.0, first_dome = 2.0;
  for (double h = 0.5; h <= 1.0; h += 0.01) {
    const UngerPrediction u = unger_band(h);
    if (u.best.reaches_surface) last_open = h;
    else first_dome = std::min(first_dome, h);
  }
  std::printf("[measured] Unger jump between H = %.2f and %.2f R_s\n", last_open, first_dome);
  EXPECT_GT(last_open, 0.6);
  EXPECT_LT(first_dome, 0.8);
  EXPECT_LT(last_open, first_dome);
  const UngerPrediction before = unger_band(last_open);
  EXPECT_GT(before.rc_over_rs, 0.4);  // a jump, not a continuous approach to 0
  EXPECT_EQ(unger_band(first_dome).rc_over_rs, 0.0);
}

// Pooling realisations (analysis/ensemble.hpp) against the textbook formulas worked by hand.
TEST(Ensemble, PoolsTheFiniteRealisationsWithTheirSpread) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // values 1, 2, 4 (and a missing one): mean 7/3, s^2 = ((4/3)^2 + (1/3)^2 + (5/3)^2) / 2 = 7/3
  const auto p = analysis::pool({1.0, nan, 2.0, 4.0}, {0.1, 0.5, 0.2, 0.3});
  EXPECT_EQ(p.n, 3u);
  EXPECT_NEAR(p.mean, 7.0 / 3.0, 1e-15);
  EXPECT_NEAR(p.sd, std::sqrt(7.0 / 3.0), 1e-15);
  EXPECT_NEAR(p.sem, std::sqrt(7.0 / 3.0) / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(p.within, 0.2, 1e-15);  // the missing realisation's error does not count
  const auto one = analysis::pool({5.0}, {0.1});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isnan(one.sem)) << "one realisation has no spread";
  EXPECT_TRUE(std::isnan(analysis::pool({nan, nan}).mean));
  EXPECT_TRUE(std::isnan(analysis::pool({1.0, 2.0}).within)) << "no within-run errors given";
}

// The onset fit recovers H* and lambda from exact offsets a = min(1, exp(-(H - H*)/lambda)).
TEST(OnsetFit, RecoversTheOnsetFromExactOffsets) {
  std::vector<double> H, a, e;
  for (double h = 0.5; h < 1.15; h += 0.1) H.push_back(h), a.push_back(std::min(1.0, std::exp(-(h - 0.62) / 0.35))), e.push_back(0.01);
  const auto f = analysis::fit_onset(H, a, e);
  ASSERT_TRUE(f.converged);
  EXPECT_NEAR(f.h_star, 0.62, 1e-6);
  EXPECT_NEAR(f.lambda, 0.35, 1e-6);
  EXPECT_EQ(f.points, H.size());
  EXPECT_FALSE(analysis::fit_onset({0.7, 0.8}, {0.8, 0.7}, {0.01, 0.01}).converged) << "two points fit nothing";
}


// The finite-size line y = a + b x: exact points give the line and, with errors from the weights alone,
// the textbook errors of a two-point line (x = 0, 1, equal errors e: var(a) = e^2, var(b) = 2 e^2).
TEST(LineFit, RecoversAnExactLineAndItsTwoPointErrors) {
  const auto f = analysis::fit_line({0.0, 1.0}, {2.0, 5.0}, {0.1, 0.1});
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.a, 2.0, 1e-12);
  EXPECT_NEAR(f.b, 3.0, 1e-12);
  EXPECT_NEAR(f.a_err, 0.1, 1e-12);
  EXPECT_NEAR(f.b_err, 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(std::isnan(f.chi2_per_dof));
  // Extrapolated to x = 2: a + 2b = 8 with var = var(a) + 4 cov + 4 var(b) = e^2 (1 - 4 + 8) = 5 e^2.
  EXPECT_NEAR(f.at(2.0), 8.0, 1e-12);
  EXPECT_NEAR(f.error_at(2.0), 0.1 * std::sqrt(5.0), 1e-12);
}

// Noisy points scattered as their errors say: the fit's errors cover the truth about as often as they
// should (68% within 1 sigma, over many draws), and a scatter larger than the errors scales them up.
TEST(LineFit, ErrorsCoverTheTruthAndGrowWithExcessScatter) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  const std::vector<double> x = {1.0 / 6, 1.0 / 8, 1.0 / 10, 1.0 / 15, 1.0 / 20};
  int covered = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> y;
    for (const double xi : x) y.push_back(0.9 - 0.5 * xi + noise(rng));
    const auto f = analysis::fit_line(x, y, std::vector<double>(x.size(), 0.05));
    // Scaling by chi2/dof only when above 1 widens the intervals: coverage at least the nominal 68%.
    covered += std::fabs(f.a - 0.9) <= f.a_err;
  }
  const double coverage = static_cast<double>(covered) / trials;
  EXPECT_GT(coverage, 0.68 - 0.03);  // 3 binomial standard errors below (sd 0.010)
  EXPECT_LT(coverage, 0.90);
  const auto wide = analysis::fit_line(x, {0.8, 1.0, 0.8, 1.0, 0.8}, std::vector<double>(5, 0.01));
  EXPECT_TRUE(wide.scaled);
  EXPECT_GT(wide.chi2_per_dof, 10.0);
  EXPECT_FALSE(analysis::fit_line({1.0}, {1.0}, {0.1}).ok);
  EXPECT_FALSE(analysis::fit_line({1.0, 1.0}, {1.0, 2.0}, {0.1, 0.1}).ok) << "one x: no slope";
}

TEST(Pareto, KeepsThePointsNoOtherBeatsOnBothCostAndLoss) {
  //                                0     1     2     3     4     5
  const std::vector<double> cost = {1.0, 2.0, 3.0, 4.0, 2.0, NAN};
  const std::vector<double> loss = {0.5, 0.6, 0.2, 0.1, 0.3, 0.0};
  const auto f = analysis::pareto_front(cost, loss);
  // 1 is beaten by 4 (same cost, lower loss); 5 has no cost.
  EXPECT_EQ(f, (std::vector<std::size_t>{0, 4, 2, 3}));
}

}  // namespace
}  // namespace dem
