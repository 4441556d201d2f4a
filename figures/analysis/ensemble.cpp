#include "analysis/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem::analysis {

Pooled pool(const std::vector<double>& values, const std::vector<double>& within) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Pooled p;
  double sum = 0.0, within_sum = 0.0;
  std::size_t within_n = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (!std::isfinite(values[k])) continue;
    sum += values[k], ++p.n;
    if (k < within.size() && std::isfinite(within[k])) within_sum += within[k], ++within_n;
  }
  p.mean = p.n > 0 ? sum / static_cast<double>(p.n) : nan;
  p.within = within_n > 0 ? within_sum / static_cast<double>(within_n) : nan;
  if (p.n < 2) {
    p.sd = p.sem = nan;
    return p;
  }
  double ss = 0.0;  // two passes: the spread is small next to the mean for rigidly turning bins
  for (const double v : values)
    if (std::isfinite(v)) ss += (v - p.mean) * (v - p.mean);
  p.sd = std::sqrt(ss / static_cast<double>(p.n - 1));
  p.sem = p.sd / std::sqrt(static_cast<double>(p.n));
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace dem::analysis
