// `shear3d eta RESULTS/plan.json [--jobs N]`: the batch's overall ETA, printed by make after each run:
// runs done and to go, and the time the runs to go take at the speed measured on this machine: the median
// particle-steps/s of the plan's finished runs (their driven stages, run.h5), or `make bench`'s record
// before any has finished. Each run's cost is the plan's estimate of its driven particle-steps.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "cli/batch.hpp"
#include "cli/cost_estimate.hpp"
#include "core/error.hpp"
#include "io/run_file_data.hpp"
#include "io/text_file.hpp"

namespace dem::app {

int eta_command(const std::string& plan_path, int jobs, const std::string& argv0) {
  namespace fs = std::filesystem;
  const auto plan = nlohmann::json::parse(io::read_text(plan_path));
  std::vector<double> rates;
  double to_go = 0.0;
  int done = 0, left = 0;
  for (const auto& r : plan.at("runs")) {
    const fs::path run = fs::path(r.at("dir").get<std::string>()) / "run.h5";
    if (fs::exists(run)) {
      ++done;
      try {
        const double rate = io::read_run_speed(run);
        if (rate > 0.0) rates.push_back(rate);
      } catch (const std::exception&) {  // an unreadable run says nothing about the speed
      }
    } else {
      ++left;
      to_go += r.value("driven_particle_steps", 0.0);
    }
  }
  std::string source;
  double rate = 0.0;
  if (!rates.empty()) {
    std::nth_element(rates.begin(), rates.begin() + static_cast<std::ptrdiff_t>(rates.size() / 2), rates.end());
    rate = rates[rates.size() / 2];
    source = fmt::format("median of the {} finished runs", rates.size());
  } else if (const auto speed = measured_speed(argv0)) {
    rate = speed->particle_steps_per_s;
    source = "measured by " + speed->source;
  }
  const int n = done + left;
  if (left == 0) fmt::print("batch: all {} runs done\n", n);
  else if (rate > 0.0)
    fmt::print("batch: {} of {} runs done; ETA about {:.0f} min for the {} to go ({:.3g} driven particle-steps at {:.3g} particle-steps/s "
               "per job, {}, {} job{} side by side)\n",
               done, n, to_go / rate / std::max(1, std::min(jobs, left)) / 60.0, left, to_go, rate, source, jobs, jobs == 1 ? "" : "s");
  else
    fmt::print("batch: {} of {} runs done; ETA unknown until a run finishes or `make bench` measures this machine\n", done, n);
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
