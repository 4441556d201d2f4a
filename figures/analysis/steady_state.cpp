#include "analysis/steady_state.hpp"

#include <cmath>
#include <cstdio>

namespace dem::analysis {

TrendTest trend_test(const std::string& name, const std::vector<double>& time, const std::vector<double>& value,
                     double start, double end, const std::vector<double>& weight) {
  TrendTest out;
  out.name = name;
  out.window = end - start;
  std::vector<double> t, y, w;
  for (std::size_t k = 0; k < time.size() && k < value.size(); ++k) {
    const double wk = weight.empty() ? 1.0 : k < weight.size() ? weight[k] : NAN;
    if (time[k] > start && time[k] <= end && std::isfinite(value[k]) && wk > 0.0 && std::isfinite(wk))
      t.push_back(time[k]), y.push_back(value[k]), w.push_back(wk);
  }
  out.samples = t.size();
  if (t.size() < 2 * kSteadyBlocks) {
    out.reason = std::to_string(t.size()) + " finite samples in the averaging window, fewer than " +
                 std::to_string(2 * kSteadyBlocks);
    return out;
  }
  // Block means, in time order, of (nearly) equal numbers of samples (values weighted).
  std::vector<double> bt(kSteadyBlocks, 0.0), by(kSteadyBlocks, 0.0);
  for (int b = 0; b < kSteadyBlocks; ++b) {
    const std::size_t lo = t.size() * b / kSteadyBlocks, hi = t.size() * (b + 1) / kSteadyBlocks;
    double wsum = 0.0;
    for (std::size_t k = lo; k < hi; ++k) bt[b] += t[k], by[b] += w[k] * y[k], wsum += w[k];
    bt[b] /= static_cast<double>(hi - lo);
    by[b] /= wsum;
  }
  out.block_time = bt;
  out.block_value = by;
  // Ordinary least squares y = a + b t; var(b) = s^2 / Sxx with s^2 = RSS / (n - 2).
  double mt = 0.0, my = 0.0;
  for (int b = 0; b < kSteadyBlocks; ++b) mt += bt[b], my += by[b];
  mt /= kSteadyBlocks, my /= kSteadyBlocks;
  double sxx = 0.0, sxy = 0.0;
  for (int b = 0; b < kSteadyBlocks; ++b) sxx += (bt[b] - mt) * (bt[b] - mt), sxy += (bt[b] - mt) * (by[b] - my);
  out.mean = my;
  out.t_centre = mt;
  out.slope = sxy / sxx;
  double rss = 0.0;
  for (int b = 0; b < kSteadyBlocks; ++b) {
    const double r = by[b] - my - out.slope * (bt[b] - mt);
    rss += r * r;
  }
  out.slope_err = std::sqrt(rss / (kSteadyBlocks - 2) / sxx);
  out.drift = out.slope * out.window;
  out.tested = out.slope_err > 0.0 && std::isfinite(out.slope_err);
  if (!out.tested) {
    out.reason = "the block means lie on a line (no scatter to judge a trend by)";
    return out;
  }
  out.t = out.slope / out.slope_err;
  out.flagged = std::fabs(out.t) > kSteadyTCritical;
  return out;
}

SteadyVerdict steady_verdict(std::vector<TrendTest> tests) {
  SteadyVerdict v;
  bool any_tested = false, any_flagged = false;
  for (const auto& t : tests) any_tested = any_tested || t.tested, any_flagged = any_flagged || t.flagged;
  v.verdict = any_flagged ? "not steady" : any_tested ? "steady" : "untested";
  v.tests = std::move(tests);
  return v;
}

std::string steady_test_text() {
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "a least-squares line through %d block means of the averaging window, flagged when |t| of its slope > %.3f "
                "(t(%d), two-sided p = 0.001)",
                kSteadyBlocks, kSteadyTCritical, kSteadyBlocks - 2);
  return buf;
}

std::string SteadyVerdict::line() const {
  std::string s = verdict;
  const char* sep = ": ";
  for (const auto& t : tests) {
    char buf[512];
    if (t.tested)
      std::snprintf(buf, sizeof buf, "%s%s trend t = %+.2f (|t| > %.3f flags), drift %+.3g over %.0f tau (mean %.4g)", sep,
                    t.name.c_str(), t.t, kSteadyTCritical, t.drift, t.window, t.mean);
    else
      std::snprintf(buf, sizeof buf, "%s%s untested (%s)", sep, t.name.c_str(), t.reason.c_str());
    s += buf;
    sep = "; ";
  }
  return s;
}

}  // namespace dem::analysis
