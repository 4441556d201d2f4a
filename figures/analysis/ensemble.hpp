// Pooling independent realisations of one quantity: the mean over realisations with the standard error
// from their spread (the honest error of a chaotic flow: each realisation starts from its own pack), and
// beside it the mean of the realisations' own within-run errors, which measure only one run's time
// fluctuations. Numerics only: no files, no specs.
#pragma once

#include <cstddef>
#include <vector>

namespace dem::analysis {

struct Pooled {
  double mean = 0.0;    // over the realisations with a finite value (NaN if none)
  double sd = 0.0;      // their sample standard deviation (n - 1; NaN below 2)
  double sem = 0.0;     // standard error of the mean, sd / sqrt(n) (NaN below 2)
  std::size_t n = 0;    // realisations with a finite value
  double within = 0.0;  // mean of the finite within-run errors of those realisations (NaN if none)
};

// values[k], within[k]: realisation k's value and its within-run error (NaN: missing, e.g. a failed fit).
// `within` may be empty (a quantity without a within-run error).
Pooled pool(const std::vector<double>& values, const std::vector<double>& within = {});

// The median of the values (NaN if there are none).
double median(std::vector<double> values);

}  // namespace dem::analysis
