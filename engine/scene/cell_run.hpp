// One split-bottom cell run: build the bottom and insert grains, settle, trim to H, drive the disk,
// discard the spin-up transient, then average omega(r, h). The protocol only: no files, no specs.
#pragma once

#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "measure/observable_series.hpp"
#include "measure/omega_field.hpp"
#include "scene/cell_config.hpp"
#include "scene/packing.hpp"
#include "scene/target_outcome.hpp"
#include "sim/simulation.hpp"

namespace dem::scene {

struct StageTiming {
  std::string name;
  long steps = 0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
};

// How averaging to a target ended (CellConfig::target_observable; empty observable: not asked).

struct CellRunResult {
  CellConfig config;
  PackingStats packing;              // after trimming
  SettleReport settle;
  measure::OmegaResult omega;
  std::vector<StageTiming> stages;   // build, settle, transient, average
  std::string effects;               // the active physics, as the force field describes it
  long neighbor_builds = 0;
  double wall_s = 0.0;               // whole run
  double cpu_s = 0.0;                // CPU time of this process over the whole run (std::clock)
  double particle_steps_per_s = 0.0; // of the driven stages (transient + average) run by this process
  long resumed_from_step = -1;       // >= 0: this process resumed a checkpoint taken at that step
  SimulationState final_state;       // the grains at the end (a later run may start from them)
  TargetOutcome target;              // averaging to a target, if the config asks for it
  std::optional<EnergyBudget> energy; // the driven stages' energy budget, if the config keeps one
  measure::ObservableSeries observables;  // the driven stages' time series (no samples: output.observables_interval = 0)
};

// Called as stages progress: (stage name, steps done in stage, steps in stage, simulation).
using ProgressFn = std::function<void(const std::string&, long, long, const Simulation&)>;
// Called every snapshot_interval during the averaging stage (if snapshot_interval > 0).
using SnapshotFn = std::function<void(const Simulation&)>;

// The state of a cell run in its driven stages: enough to resume it so that the result is bitwise
// the one of an uninterrupted run.
struct CellCheckpoint {
  std::string stage;              // "transient" or "average"
  SimulationState sim;
  PackingStats packing;
  SettleReport settle;
  long transient_end_step = 0;    // global step numbers at which the stages end
  long average_end_step = 0;
  measure::OmegaField::State field;  // the averages so far (stage "average")
  measure::ObservableSeries observables;  // the time series so far
  long drive_start_step = 0;      // the disk started turning (the series' origin)
};

struct CheckpointHooks {
  long every_steps = 0;                               // 0: no checkpoints
  std::function<void(const CellCheckpoint&)> save;    // called at global multiples of every_steps
  const CellCheckpoint* resume = nullptr;             // continue this run instead of starting one
  // With a target (CellConfig::target_observable): the observable's within-run error from the result so
  // far (its omega field filled in); NaN if it cannot be measured yet.
  std::function<double(const CellRunResult&)> measure_target;
};

// Grains to start from instead of inserting and settling them: the shared pack, an earlier run's final
// state, a LAMMPS packing. They are cut at H (if any mobile centre lies above) and then driven.
struct CellStart {
  std::function<Simulation(const SimulationParams&)> make;  // the simulation as loaded
  bool settle = false;     // settle first (a packing built elsewhere may still be moving)
  SettleReport settled;    // how the start was settled, if it was (e.g. the pack's report), for the record
};

// Builds the settled, trimmed, undriven cell. With a domain, every process builds the same grains and
// the run is shared among them from the first settling step (collective).
Simulation build_cell(const CellConfig& cfg, SettleReport* settle_report = nullptr, const ProgressFn& progress = {},
                      Domain* domain = nullptr);
SimulationParams simulation_params(const CellConfig& cfg);

// The settled, trimmed, undriven cell a run begins with: built and settled here, or loaded from `start`
// (settled if it asks for it, its drive stopped, cut at H).
Simulation start_cell(const CellConfig& cfg, const CellStart* start, SettleReport* settle_report = nullptr,
                      const ProgressFn& progress = {}, Domain* domain = nullptr);

// Cuts `sim` at the fill height; leaves it untouched (lists, bits) if no mobile centre is above.
void cut_at_fill_height(Simulation& sim, const CellConfig& cfg);

// With a domain the run is shared among its processes (collective: every process calls it alike and
// gets the same result; checkpoints and the final state hold all grains).
CellRunResult run_cell(const CellConfig& cfg, const ProgressFn& progress = {}, const SnapshotFn& snapshot = {},
                       const CheckpointHooks& checkpoints = {}, const CellStart* start = nullptr, Domain* domain = nullptr);

}  // namespace dem::scene
