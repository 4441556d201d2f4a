// The accuracy study's results: every row judged against its knob's reference, the Pareto fronts, the
// finite-size extrapolations, the knobs' verdicts and the presets' estimated costs. What accuracy.json
// holds, and what ACCURACY.md and the plot show.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

#include "cli/accuracy/rows.hpp"

namespace dem::app::accuracy {

struct Results {
  std::vector<Row> rows;
  // Per row and observable: the deviation from the row's reference and its error (NaN: none).
  std::vector<std::vector<double>> dev, err;
  nlohmann::json study;       // the whole study's runs and packs (study_totals)
  nlohmann::json rows_json;   // per row: status, cost, observables (accuracy.json "rows")
  nlohmann::json fronts;      // per observable: the rows on its Pareto front
  nlohmann::json finite_size; // a + b / R_s per knob with extrapolate_to
  nlohmann::json tolerance;   // the spec's stated tolerances ({} if none)
  nlohmann::json claims, supported, refinement;  // see knob_verdicts.hpp
  nlohmann::json best, best_any;  // the most accuracy per CPU hour, measurable and of all (null: none)
  double rate = NAN;          // the rows' median particle-steps per CPU second
  nlohmann::json marks;       // the presets at their estimated cost
  std::size_t complete = 0, unstable = 0, failed = 0;  // rows by status
};

// The results of the rows of `plan` (read_rows) and the study's totals (study_totals).
Results judge_study(const nlohmann::json& plan, std::vector<Row> rows, nlohmann::json study);
// The accuracy.json document.
nlohmann::json accuracy_json(const nlohmann::json& plan, const Results& res);

}  // namespace dem::app::accuracy
