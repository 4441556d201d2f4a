// `shear3d accuracy RESULTS/plan.json`: the accuracy-cost study's outputs from its rows' pooled ensembles
// and run files. Nothing is timed here: a row's cost is what its runs recorded (run.h5: cpu_s, wall_s,
// particle-steps; /settle: its packs' settling), so it is the cost of exactly the runs behind it.
//   accuracy.json   one row per (knob, value): cost, status (a run that went unstable is reported with
//                   the guard's diagnosis, never as a number), and per observable the ensemble mean,
//                   standard error, n and the deviation from the knob's reference with the combined error;
//                   the finite-size extrapolations, the claims, the Pareto fronts
//   ACCURACY.md     the same as tables
//   accuracy.png/.pdf  per observable |deviation| against CPU time (log-log), one symbol per knob, the front
// The parts, in engine/apps/accuracy/: rows (the runs and rows as recorded), judgement (the verdicts, on
// plain numbers), results and knob_verdicts (what accuracy.json holds), markdown, plot.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "cli/accuracy/markdown.hpp"
#include "cli/accuracy/plot.hpp"
#include "cli/accuracy/results.hpp"
#include "cli/accuracy/rows.hpp"
#include "cli/batch.hpp"
#include "core/error.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace fs = std::filesystem;

int accuracy_command(const std::string& plan_path) {
  const auto plan = nlohmann::json::parse(io::read_text(plan_path));
  if (plan.value("kind", "") != "accuracy") throw InputError(plan_path + ": not the plan of an accuracy study (shear3d plan --study ...)");
  const fs::path R = fs::path(plan_path).parent_path();

  const auto records = accuracy::read_records(plan, R);
  nlohmann::json study = accuracy::study_totals(records);
  const accuracy::Results res = accuracy::judge_study(plan, accuracy::read_rows(plan, R, records), std::move(study));
  io::write_text_atomically(R / "accuracy.json", accuracy::accuracy_json(plan, res).dump(1) + "\n");
  accuracy::write_markdown(plan, res, R / "ACCURACY.md");
  accuracy::write_plot(plan, res, R);

  const std::size_t incomplete = res.rows.size() - res.complete - res.unstable - res.failed;
  fmt::print("accuracy: {} rows ({} with numbers, {} unstable, {} failed, {} incomplete) -> {}\n", res.rows.size(), res.complete,
             res.unstable, res.failed, incomplete, (R / "ACCURACY.md").string());
  return static_cast<int>(incomplete == 0 ? ExitCode::ok : ExitCode::failure);
}

}  // namespace dem::app
