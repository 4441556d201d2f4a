// The report's steady-state section: every run of a plan with its check's verdict (RUN/analysis.json
// "steady_state", steady/steady_check.hpp), the runs that are not steady named with their trends.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace dem::app {

struct SteadyRuns {
  nlohmann::json summary;  // {steady, not_steady, untested (counts), flagged: [{id, H_over_Rs, line}]}
  std::string markdown;    // "## Steady state" and its table
};

SteadyRuns steady_runs(const nlohmann::json& plan);

}  // namespace dem::app
