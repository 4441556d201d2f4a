#include "cli/progress.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace dem::app {

namespace {
// Under a parallel make several runs share one terminal: redrawing one line in place would make their
// lines overwrite each other, so each prints labelled plain lines instead (more often than in a log).
bool parallel_make() {
  const char* flags = std::getenv("MAKEFLAGS");
  return flags && std::strstr(flags, "jobserver") != nullptr;
}
}  // namespace

Progress::Progress(bool quiet, double plain_every_s, std::string label)
    : quiet_(quiet),
      tty_(isatty(fileno(stderr)) != 0 && !parallel_make()),
      label_(std::move(label)),
      plain_every_s_(isatty(fileno(stderr)) != 0 && parallel_make() ? std::min(plain_every_s, 10.0) : plain_every_s), start_(Clock::now()),
      last_print_(start_), stage_start_(start_) {}

void Progress::update(const std::string& stage, long done, long total, std::size_t grains, double sim_time, const std::string& note) {
  if (quiet_) return;
  const auto now = Clock::now();
  const bool new_stage = stage != stage_;
  if (new_stage) {
    stage_ = stage;
    stage_start_ = now;
    stage_first_step_ = done;
  }
  const double since_print = std::chrono::duration<double>(now - last_print_).count();
  if (!new_stage && since_print < (tty_ ? 0.1 : plain_every_s_)) return;
  last_print_ = now;
  const double stage_s = std::chrono::duration<double>(now - stage_start_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = stage_s > 0 ? static_cast<double>(done - stage_first_step_) * grains / stage_s : 0.0;
  const double frac = total > 0 ? static_cast<double>(done) / total : 0.0;
  const double steps_per_s = stage_s > 0 ? (done - stage_first_step_) / stage_s : 0.0;
  const double eta = steps_per_s > 0 ? (total - done) / steps_per_s : 0.0;
  // At a stage's first line nothing has been timed yet: say so rather than print a rate of 0.
  const bool timed = done > stage_first_step_ && stage_s > 0;
  const std::string rate_text = timed ? fmt::format("{:.3g} particle-steps/s", rate) : "rate pending";
  // The whole run: this stage's remaining steps and every later stage's, at this stage's rate (settling's
  // steps are its longest, so while it lasts the run's ETA is an upper bound).
  long later = 0;
  bool after = false, planned = false;
  for (const auto& [name, steps] : plan_) {
    if (after) later += steps;
    if (name == stage) after = planned = true;
  }
  std::string eta_text = timed ? fmt::format("stage ETA {:.0f} s", eta) : "stage ETA pending";
  if (planned && timed)
    eta_text += fmt::format(", run ETA {}{:.0f} s", stage == "settle" ? "<= " : "", (total - done + later) / steps_per_s);
  const std::string time_text = std::isfinite(sim_time) ? fmt::format("  t = {:.1f} tau", sim_time) : "";
  const std::string line = (label_.empty() ? "" : "[" + label_ + "] ") +
                           fmt::format("{:<10} {:5.1f}%  {}/{} steps{}  {}  elapsed {:.0f} s  {}", stage, 100.0 * frac, done,
                                       total, time_text, rate_text, elapsed, eta_text) +
                           (note.empty() ? "" : "  " + note);
  if (tty_) std::fprintf(stderr, "\r\033[2K%s", line.c_str());
  else std::fprintf(stderr, "%s\n", line.c_str());
}

void Progress::finish() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace dem::app
