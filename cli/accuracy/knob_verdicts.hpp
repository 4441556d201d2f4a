// The knobs' verdicts in accuracy.json, from the rows through the plain judgement (judgement.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include "cli/accuracy/results.hpp"

namespace dem::app::accuracy {

// Per knob with a claim: whether it holds (res.rows, res.dev, res.err).
nlohmann::json claims_of(const nlohmann::json& plan, const Results& res);
// Per knob, against res.tolerance: the rows within, unresolved, outside, different and consistent, the
// cheapest within and consistent, and the base preset's row ([] without a tolerance).
nlohmann::json supported_of(const nlohmann::json& plan, const Results& res);
// Sets res.refinement (per knob of res.supported: from its base row to its reference, the extra CPU time
// and the gain per observable), res.best and res.best_any.
void set_refinement(const nlohmann::json& plan, Results& res);

}  // namespace dem::app::accuracy
