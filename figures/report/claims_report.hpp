// The claims report: each claim of Cheng et al. (2006) judged on the pooled ensembles (`shear3d report`).
#pragma once

#include <string>

namespace dem::app {

// RESULTS/summary.json and RESULTS/REPORT.md: the paper's claims against this preset's numbers.
int report_command(const std::string& plan);

}  // namespace dem::app
