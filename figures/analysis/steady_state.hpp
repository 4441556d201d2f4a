// Did the flow reach steady state before averaging? A trend test on the averaging window of a time series
// (run.h5 /observables): the window's samples are cut into kBlocks equal blocks in time order, a straight
// line is fitted by ordinary least squares to the block means against the blocks' mean times, and its
// slope b is tested against zero with Student's t on kBlocks - 2 degrees of freedom, its standard error
// from the residuals. Blocks of the window's eighth (10 tau and more in the presets) are much longer than
// the series' correlation times (the field's tau_int, analysis.json "correlation"), so block means are
// close to independent, as the t test assumes. A series is flagged when |t| exceeds the two-sided 0.1%
// point of t(6) = 5.959: a steady run is flagged once in a thousand series, so a study of 39 runs x 2
// series sees a false flag about once in 13 studies. Numerics only.
#pragma once

#include <string>
#include <vector>

namespace dem::analysis {

inline constexpr int kSteadyBlocks = 8;
inline constexpr double kSteadyTCritical = 5.959;  // t(6), two-sided p = 0.001

struct TrendTest {
  std::string name;
  bool tested = false;        // false: fewer than 2 finite samples in some block (reason says why)
  std::string reason;
  double mean = 0.0;          // of the block means
  double t_centre = 0.0;      // tau: the mean of the blocks' times (the fitted line passes through (t_centre, mean))
  double slope = 0.0;         // per tau
  double slope_err = 0.0;     // per tau
  double t = 0.0;             // slope / slope_err
  double drift = 0.0;         // slope x window length: the change the trend makes over the window
  double window = 0.0;        // tau
  std::size_t samples = 0;    // finite samples in the window
  bool flagged = false;       // |t| > kSteadyTCritical
  std::vector<double> block_time, block_value;  // what the line is fitted to
};

// The test on the samples with start < time <= end (the averaged field's samples); NaN samples (an empty axis bin) are skipped. With
// `weight` (one per sample, e.g. omega_0's moment sum m r^2) a block's value is the weighted mean, the
// ratio of sums the averaged field takes; samples of weight <= 0 are skipped.
TrendTest trend_test(const std::string& name, const std::vector<double>& time, const std::vector<double>& value,
                     double start, double end, const std::vector<double>& weight = {});

struct SteadyVerdict {
  std::string verdict;  // "steady", "not steady" or "untested"
  std::vector<TrendTest> tests;
  std::string line() const;  // one line: the verdict and each series' t and drift
};

SteadyVerdict steady_verdict(std::vector<TrendTest> tests);

// The test in one sentence, from the constants above (analysis.json, REPORT.md).
std::string steady_test_text();

}  // namespace dem::analysis
