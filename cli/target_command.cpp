// `shear3d target RESULTS/plan.json NAME=ERROR`: whether a study's ensembles meet a target standard error
// (the spread of the realisations, sem = sd/sqrt(n)) at every fill height where the observable has a
// value, and if not, how many realisations would: n (sem / target)^2 from each height's own spread, the
// largest over the heights, at least one more than the study has. `make reproduce TARGET=R_c=0.01` adds
// realisations until this says "met" (the first realisations' runs are reused: a realisation's seed does
// not depend on how many there are).
// Prints a line per height, then the verdict; with --needed only the number (0: met).
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "cli/batch.hpp"
#include "pipeline/json_numbers.hpp"
#include "core/error.hpp"
#include "io/text_file.hpp"
#include "spec/cell_spec.hpp"

namespace dem::app {

namespace fs = std::filesystem;

int target_command(const std::string& plan_path, const std::string& target, bool needed_only) {
  std::string name;
  double goal = 0.0;
  if (!spec::parse_target(target, name, goal)) name.clear();
  if (name.empty() || !(goal > 0.0))
    throw InputError("TARGET '" + target + "': expected <observable>=<standard error > 0>, e.g. R_c=0.01 (R_c, W, omega0, A, a, sigma)");
  const auto plan = nlohmann::json::parse(io::read_text(plan_path));
  const fs::path R = fs::path(plan_path).parent_path();
  const int have = plan.at("realisations").get<int>();
  int need = 0;
  std::string worst;
  for (const auto& h : plan.at("heights")) {
    const fs::path file = R / h.at("ensemble").get<std::string>();
    if (!fs::exists(file)) throw InputError(file.string() + " is missing: run the study (make reproduce) first");
    const auto e = nlohmann::json::parse(io::read_text(file));
    const auto& q = e.at("numbers").at(name);
    const double mean = number_or_nan(q.at("mean")), sem = number_or_nan(q.at("sem"));
    const double n = number_or_nan(q.at("n"));
    if (!std::isfinite(mean)) continue;  // not defined at this height (e.g. no axial fit below H*)
    // Realisations with a value per realisation run (some fits fail): scale the count back to runs.
    const double per_run = n / have;
    // In double, capped before the conversion: a target far below the spread asks for more than an int holds.
    int here = 0;
    if (!std::isfinite(sem)) here = have + 1;  // one value: no spread yet
    else if (sem > goal) here = static_cast<int>(std::min(1e9, std::max(have + 1.0, std::ceil(n * (sem / goal) * (sem / goal) / per_run))));
    if (!needed_only)
      fmt::print("  {}  {} = {:.4g} +- {} (n = {:g}){}\n", h.at("label").get<std::string>(), name, mean,
                 std::isfinite(sem) ? fmt::format("{:.3g}", sem) : "?", n, here ? fmt::format("  -> {} realisations", here) : "");
    if (here > need) need = here, worst = h.at("label").get<std::string>();
  }
  if (needed_only) fmt::print("{}\n", need);
  else if (need == 0) fmt::print("target {} <= {:g}: met at every height with {} realisations\n", name, goal, have);
  else fmt::print("target {} <= {:g}: not met ({} realisations); {} would meet it (set by {})\n", name, goal, have, need, worst);
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
