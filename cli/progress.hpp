// Progress of a run on stderr: on a terminal one line redrawn at most 10 times a second; off a
// terminal (CI, logs) one plain line every `plain_every_s` seconds and at every stage change; on a
// terminal shared by the runs of a parallel make, labelled plain lines every 10 s.
#pragma once

#include <chrono>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace dem::app {

class Progress {
 public:
  // `label` prefixes every line (e.g. "H=0.40R_s"), so the lines of runs side by side can be told apart.
  explicit Progress(bool quiet, double plain_every_s = 30.0, std::string label = "");
  // The stages to come, in order, with their steps (settling: its longest), for the whole run's ETA.
  void set_plan(std::vector<std::pair<std::string, long>> stages) { plan_ = std::move(stages); }
  // stage, steps done and total in the stage, grains in the scene, the simulated time (tau, NaN: not
  // shown), an optional note (e.g. "KE 3e-4").
  void update(const std::string& stage, long done, long total, std::size_t grains, double sim_time = NAN, const std::string& note = "");
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_, tty_;
  std::string label_;
  double plain_every_s_;
  Clock::time_point start_, last_print_, stage_start_;
  std::string stage_;
  long stage_first_step_ = 0;
  std::vector<std::pair<std::string, long>> plan_;
};

}  // namespace dem::app
