#include "cli/run_log.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "io/text_file.hpp"

namespace dem::app {

void RunLog::start(const std::string& run_id, const std::string& revision, const std::string& command_line,
                   const std::string& started_utc, const std::string& initial, const std::string& spec_source,
                   const std::string& spec_text) {
  head = fmt::format("# shear3d run {}\ncode revision: {}\ncommand: {}\nstarted: {} (UTC)\nstarting from: {}\n\n# resolved spec ({})\n{}\n",
                     run_id, revision, command_line, started_utc, initial, spec_source, spec_text);
  io::write_text_atomically(path, head + "\n# running\n");
}

void RunLog::finish(const scene::CellRunResult& r, const std::string& finished_utc, const std::string& steady_line) {
  std::string s = head + "\n# stages\n";
  for (const auto& st : r.stages)
    s += fmt::format("  {:<13} {:>10} steps {:10.1f} s  {:.3g} particle-steps/s\n", st.name, st.steps, st.wall_s, st.particle_steps_per_s);
  s += fmt::format("  whole run     {:>10}       {:10.1f} s wall, {:.1f} s CPU\n", "", r.wall_s, r.cpu_s);
  if (r.resumed_from_step >= 0) s += fmt::format("  resumed from a checkpoint at step {}\n", r.resumed_from_step);
  double overlap = 0.0;
  if (const auto* c = r.observables.find("overlap_max"))
    for (double v : c->values) overlap = std::max(overlap, v);
  const auto& g = r.config.guard;
  s += fmt::format("\n# stability guard\npassed: no grain above {:g} d/tau, no overlap delta/d above {:g}, none escaped the cell; "
                   "largest overlap in the time series delta/d = {:.3g}\n",
                   g.max_speed, g.max_overlap_ratio, overlap);
  s += fmt::format("\n# effects\n{}\n", r.effects);
  if (!steady_line.empty()) s += "\n# steady state (shear3d analyze)\n" + steady_line + "\n";
  s += fmt::format("\nfinished: {} (UTC)\n", finished_utc);
  io::write_text_atomically(path, s);
}

void RunLog::fail(const std::string& diagnosis, const std::string& finished_utc) {
  io::write_text_atomically(path, head + fmt::format("\n# FAILED at {} (UTC)\n{}\n", finished_utc, diagnosis));
}

}  // namespace dem::app
