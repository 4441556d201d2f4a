// The batch behind `make reproduce` / `make figN`:
//   plan     expands experiments/ (cell, sweep, figure specs) with a preset into RESULTS/plan.mk, a
//            makefile with one target per shared pack, per run (named by its run id) and per figure,
//            and RESULTS/plan.json + RESULTS/<figure>/plan.json manifests (rewritten only when changed, so
//            make rebuilds only what a change touches)
//   figure   gathers a figure's runs (checks each run file and its id) into RESULTS/<figure>/runs.json
//   summary  after a batch: runs done, reused, failed or missing, and the wall time
#pragma once

#include <string>
#include <vector>

#include "regression/regression.hpp"
#include "report/claims_report.hpp"

namespace dem::app {

struct PlanArgs {
  std::string experiments = "experiments";  // directory with cell.toml, sweep.toml, fig*.toml
  std::string preset;                       // a file, or a name under <experiments>/presets/
  std::vector<std::string> overrides;
  std::string results;                      // default results/<preset name>
  std::string shear3d;                      // the binary the makefile calls (default: this one)
  std::vector<std::string> reuse;           // other results trees: finished runs and packs of the same id are hard-linked
  std::string study;                        // a study spec other than the figures' (experiments/accuracy/<preset>.toml)
  std::vector<std::string> knobs;           // with study: only these knobs' rows (empty: all)
};

struct SummaryArgs {
  std::string plan;       // RESULTS/plan.json
  double since = 0.0;     // the batch's start, seconds since the epoch
  std::string targets = "all";  // "all", "runs" or figure names (comma separated)
};

int plan_command(const PlanArgs& args);
// The batch's overall ETA from the speed measured on this machine (apps/eta_command.cpp).
int eta_command(const std::string& plan, int jobs, const std::string& argv0);
// plan --study experiments/accuracy/<preset>.toml: the accuracy-cost study's graph (apps/accuracy_plan_command.cpp).
int accuracy_plan_command(const PlanArgs& args);
// RESULTS/accuracy.json, ACCURACY.md and accuracy.png/.pdf from the study's pooled rows.
int accuracy_command(const std::string& plan);
// Whether a study's ensembles meet a target standard error NAME=ERROR, and the realisations that would.
int target_command(const std::string& plan, const std::string& target, bool needed_only);
int figure_command(const std::string& figure_plan);
int summary_command(const SummaryArgs& args);
// The realisations of one fill height (RESULTS/plan.json "heights", by label) pooled into
// RESULTS/ensemble/<label>.json (apps/pool_command.cpp documents the layout).
int pool_command(const std::string& plan, const std::string& label);
}  // namespace dem::app
