// One observable of one row of the accuracy study: its ensemble mean and errors (plain numbers).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace dem::app::accuracy {

struct Value {
  // sem: the realisations' spread, sd/sqrt(n); error: the one used, sem floored at within/sqrt(n) (two
  // realisations can agree by chance far better than their own time noise allows; NaN with n < 2).
  double mean = NAN, sem = NAN, within = NAN, error = NAN;
  double n = 0;
  std::vector<std::string> runs;  // the run ids behind it (for nested comparisons)
  double sd = NAN;
};

// Sets v.error from its sem, within and n.
inline void set_error(Value& v) {
  v.error = v.n >= 2 && std::isfinite(v.sem) ? std::max(v.sem, std::isfinite(v.within) ? v.within / std::sqrt(v.n) : 0.0) : NAN;
}

}  // namespace dem::app::accuracy
