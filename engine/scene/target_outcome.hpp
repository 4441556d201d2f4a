// How a run averaging to a target error ended (protocol.target_error): plain numbers, read back from run
// files without the simulator.
#pragma once

#include <limits>
#include <string>

namespace dem::scene {

struct TargetOutcome {
  std::string observable;
  double target = 0.0;
  double reached = std::numeric_limits<double>::quiet_NaN();  // the within-run error at the end
  bool met = false;
  double averaged_time = 0.0;  // tau averaged in all
  double extra_wall_s = 0.0;   // wall time past protocol.average_time (this process, this invocation)
};

}  // namespace dem::scene
