// H* from pooled ensembles (Fig. 5's inset, and the accuracy study's H* rows): the onset fit of
// analysis/onset_fit.hpp per realisation, on that realisation's offsets a(H) against its own measured
// free surface H_m (the asked H where it has none), then pooled over the realisations: the spread of
// their H* is its error. A realisation's fit counts only if it converged to 0 < H* < its tallest H.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "analysis/ensemble.hpp"

namespace dem::app {

struct SweepPoint {
  const nlohmann::json* ensemble;  // RESULTS/ensemble/<label>.json of one height
  double H_over_Rs;                // the asked height
};

struct PooledOnset {
  analysis::Pooled h_star, h_star_fixed, lambda;  // in R_s; within: the fits' own errors
  std::vector<double> values, errors;             // per realisation (NaN: no fit)
};

PooledOnset pooled_onset(const std::vector<SweepPoint>& sweep, std::size_t realisations);

}  // namespace dem::app
