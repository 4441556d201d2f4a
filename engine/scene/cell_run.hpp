// One split-bottom cell run: build the bottom and insert grains, settle, trim to H, drive the disk,
// discard the spin-up transient, then average omega(r, h). The protocol only: no files, no specs.
#pragma once

#include <functional>
#include <string>

#include "measure/omega_field.hpp"
#include "scene/cell_config.hpp"
#include "scene/packing.hpp"
#include "sim/simulation.hpp"

namespace dem::scene {

struct StageTiming {
  std::string name;
  long steps = 0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
};

struct CellRunResult {
  CellConfig config;
  PackingStats packing;              // after trimming
  SettleReport settle;
  measure::OmegaResult omega;
  std::vector<StageTiming> stages;   // build, settle, transient, average
  std::string effects;               // the active physics, as the force field describes it
  long neighbor_builds = 0;
  double wall_s = 0.0;               // whole run
  double particle_steps_per_s = 0.0; // of the driven stages (transient + average)
};

// Called as stages progress: (stage name, steps done in stage, steps in stage, simulation).
using ProgressFn = std::function<void(const std::string&, long, long, const Simulation&)>;
// Called every snapshot_interval during the averaging stage (if snapshot_interval > 0).
using SnapshotFn = std::function<void(const Simulation&)>;

// Builds the settled, trimmed, undriven cell.
Simulation build_cell(const CellConfig& cfg, SettleReport* settle_report = nullptr, const ProgressFn& progress = {});
SimulationParams simulation_params(const CellConfig& cfg);

CellRunResult run_cell(const CellConfig& cfg, const ProgressFn& progress = {}, const SnapshotFn& snapshot = {});

}  // namespace dem::scene
