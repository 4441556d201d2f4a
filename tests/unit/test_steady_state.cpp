// The steady-state check (analysis/steady_state.hpp, steady/steady_check.hpp): the trend test against a
// closed form, its false-alarm rate and the t(6) law on white noise, its power on a trend, the ratio of
// sums for omega_0, and a run file with a trend flagged end to end (written, read back, checked).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "analysis/steady_state.hpp"
#include "io/run_file.hpp"
#include "steady/steady_check.hpp"
#include "support/synthetic_run.hpp"

namespace dem {
namespace {

struct Series {
  std::vector<double> t, y;
};

// n samples over [0, T], white gaussian noise of standard deviation sd, plus drift * t / T.
Series noise(std::uint64_t seed, std::size_t n, double T, double sd, double drift) {
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> g(0.0, sd);
  Series s;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = T * (k + 0.5) / n;
    s.t.push_back(t), s.y.push_back(g(gen) + drift * t / T);
  }
  return s;
}

TEST(SteadyState, SlopeOfTheBlockMeansIsTheClosedForm) {
  // y = b t + e (-1)^block over 8 blocks of 10 samples at unit spacing: the blocks' times are 4.5 + 10 k
  // and the alternating part adds sum (t_k - t_mean) e (-1)^k / Sxx = -40 e / 4200 to the slope (k = 0..7).
  const double b = 0.3, e = 0.7;
  Series s;
  for (int k = 0; k < 80; ++k) s.t.push_back(k), s.y.push_back(b * k + e * ((k / 10) % 2 == 0 ? 1.0 : -1.0));
  const analysis::TrendTest t = analysis::trend_test("y", s.t, s.y, -1.0, 79.0);  // (start, end]: t = 0 is in
  ASSERT_TRUE(t.tested);
  EXPECT_NEAR(t.slope, b - 40.0 * e / 4200.0, 1e-13);
  EXPECT_NEAR(t.t_centre, 39.5, 1e-12);
  EXPECT_NEAR(t.drift, t.slope * 80.0, 1e-12);
  EXPECT_EQ(t.block_value.size(), 8u);
  EXPECT_EQ(t.samples, 80u);
}

TEST(SteadyState, WhiteNoiseFollowsTheStatedLawAndIsRarelyFlagged) {
  // |t| > 2.447 is t(6)'s two-sided 5% point: 5% of steady series, and > 5.959 0.1% (the flag).
  const int trials = 4000;
  int beyond_5pc = 0, flagged = 0;
  for (int k = 0; k < trials; ++k) {
    const Series s = noise(1000 + k, 400, 80.0, 1.0, 0.0);
    const analysis::TrendTest t = analysis::trend_test("y", s.t, s.y, 0.0, 80.0);
    ASSERT_TRUE(t.tested);
    beyond_5pc += std::fabs(t.t) > 2.447;
    flagged += t.flagged;
  }
  // Binomial standard deviations: 0.34% of 4000 at 5%, 0.05% at 0.1%; the bounds are 3 of them and more.
  EXPECT_NEAR(beyond_5pc / double(trials), 0.05, 0.011);
  EXPECT_LE(flagged, 12);  // expected 4
}

TEST(SteadyState, ATrendOfTwentyStandardErrorsIsFlagged) {
  // 400 samples of unit noise: the mean's standard error is 0.05; a drift of 2 over the window gives t of
  // about 11 (slope error 0.174 / T with 8 blocks of 50).
  int flagged = 0;
  for (int k = 0; k < 200; ++k) {
    const Series s = noise(7000 + k, 400, 80.0, 1.0, 2.0);
    flagged += analysis::trend_test("y", s.t, s.y, 0.0, 80.0).flagged;
  }
  EXPECT_GE(flagged, 180);
}

TEST(SteadyState, WeightsMakeBlocksRatiosOfSumsAndNaNsAreSkipped) {
  // A sample of weight 1e-9 with a huge ratio (a grain at the axis) barely moves its block.
  Series s = noise(3, 160, 80.0, 0.01, 0.0);
  std::vector<double> w(s.y.size(), 1.0);
  s.y[5] = 1e6, w[5] = 1e-9;
  s.y[6] = NAN;
  const analysis::TrendTest t = analysis::trend_test("y", s.t, s.y, 0.0, 80.0, w);
  ASSERT_TRUE(t.tested);
  EXPECT_EQ(t.samples, 159u);
  EXPECT_LT(std::fabs(t.block_value[0]), 0.01);
  EXPECT_FALSE(t.flagged);
  const analysis::TrendTest unweighted = analysis::trend_test("y", s.t, s.y, 0.0, 80.0);
  EXPECT_GT(unweighted.block_value[0], 1e4);
}

TEST(SteadyState, TooShortAWindowIsUntestedNotSteady) {
  const Series s = noise(4, 15, 10.0, 1.0, 0.0);
  const analysis::TrendTest t = analysis::trend_test("y", s.t, s.y, 0.0, 10.0);
  EXPECT_FALSE(t.tested);
  EXPECT_NE(t.reason.find("15 finite samples"), std::string::npos);
  EXPECT_EQ(analysis::steady_verdict({t}).verdict, "untested");
}

// A run file whose series have the given drift of the torque over an 80 tau window after 20 tau of
// transient (the transient itself holds a strong trend the check must not see).
io::RunFileData run_with_torque_drift(double drift, const std::string& name) {
  scene::CellRunResult r = test::synthetic_result();
  auto& s = r.observables;
  s.every = 100;
  s.surface_radii = {1.0, 2.0, 3.0};
  s.drive_start_time = 10.0, s.average_start_time = 30.0, s.average_end_time = 110.0;
  const Series w0 = noise(11, 200, 100.0, 0.002, 0.0), tq = noise(12, 200, 100.0, 5.0, 0.0);
  for (const auto& n : measure::kObservableNames)
    if (!n.energy_budget) s.columns.push_back({n.name, n.unit, std::string(n.name) == "surface_omega" ? 3u : 1u, {}});
  for (std::size_t k = 0; k < 200; ++k) {
    const double t = 10.0 + w0.t[k];
    s.step.push_back(static_cast<long>(std::lround(t / 5e-4)));
    s.time.push_back(t);
    for (auto& c : s.columns) {
      double v = 1.0;
      if (c.name == "omega_0") v = 0.014 + w0.y[k];
      if (c.name == "drive_torque") v = -400.0 + tq.y[k] + (t < 30.0 ? -200.0 * (30.0 - t) / 20.0 : drift * (t - 30.0) / 80.0);
      for (std::size_t j = 0; j < c.width; ++j) c.values.push_back(v);
    }
  }
  const auto path = std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()) + ".h5");
  io::RunMetadata meta;
  meta.run_id = name;
  io::write_run_file(path, r, meta);
  io::RunFileData d = io::read_run_file(path);
  std::filesystem::remove(path);
  return d;
}

TEST(SteadyState, ARunFileWithATrendIsFlaggedAndAFlatOneIsNot) {
  // Torque noise 5 m g d over 160 window samples: a drift of 40 is about 20 standard errors of the mean.
  const analysis::SteadyVerdict trend = steady::check_steady_state(run_with_torque_drift(40.0, "trend").observables);
  EXPECT_EQ(trend.verdict, "not steady");
  ASSERT_EQ(trend.tests.size(), 2u);
  EXPECT_FALSE(trend.tests[0].flagged);  // omega_0
  EXPECT_TRUE(trend.tests[1].flagged);   // the torque
  EXPECT_NEAR(trend.tests[1].drift, 40.0, 15.0);
  EXPECT_EQ(trend.tests[1].samples, 160u);  // only the averaging window's
  const analysis::SteadyVerdict flat = steady::check_steady_state(run_with_torque_drift(0.0, "flat").observables);
  EXPECT_EQ(flat.verdict, "steady") << flat.line();
  EXPECT_NE(flat.line().find("drive_torque trend t = "), std::string::npos);
  // No series at all: untested, with the reason.
  io::RunFileData none = run_with_torque_drift(0.0, "none");
  none.observables = {};
  const analysis::SteadyVerdict untested = steady::check_steady_state(none.observables);
  EXPECT_EQ(untested.verdict, "untested");
  EXPECT_NE(untested.line().find("no time series"), std::string::npos);
}

}  // namespace
}  // namespace dem
