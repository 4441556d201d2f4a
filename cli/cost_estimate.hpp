// What a run will cost before it runs: grains, steps, particle-steps, and the wall time at a measured
// speed (the particle-steps per second `shear3d bench --record` wrote for this machine).
#pragma once

#include <optional>
#include <string>

#include "scene/cell_config.hpp"

namespace dem::app {

struct CostEstimate {
  double frozen = 0.0, mobile = 0.0;  // grains (mobile from the fill volume at packing fraction 0.58)
  long transient_steps = 0, average_steps = 0, settle_steps_max = 0;
  double driven_particle_steps = 0.0;
};

CostEstimate estimate_cost(const scene::CellConfig& c);

struct MeasuredSpeed {
  double particle_steps_per_s = 0.0;
  std::string source;  // the file and what it measured
};

// The speed recorded next to the binary (build/measured-speed.json, written by `make bench`), if any.
std::optional<MeasuredSpeed> measured_speed(const std::string& argv0);
std::string speed_file_path(const std::string& argv0);

}  // namespace dem::app
