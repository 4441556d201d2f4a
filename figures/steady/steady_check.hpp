// The steady-state check of a run (analysis/steady_state.hpp's trend test) on its recorded omega_0(t) and
// disk torque over the averaging window: analysis.json "steady_state", steady.png, run.log, REPORT.md.
#pragma once

#include "analysis/steady_state.hpp"
#include "measure/observable_series.hpp"

namespace dem::steady {

// omega_0's blocks are ratios of sums (weighted by its moment sum m r^2), as the field's omega_0 is. A
// run without a series is "untested", its reason said.
analysis::SteadyVerdict check_steady_state(const measure::ObservableSeries& s);

}  // namespace dem::steady
