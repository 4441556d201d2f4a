// Reading a run file back (its layout: io/run_file.hpp): everything the analysis and the figures need,
// as plain numbers. Depends on HDF5 (privately) and small data headers only, never on the simulator, so
// the figure pipeline can read runs without linking the DEM engine.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "measure/height_profile_result.hpp"
#include "measure/observable_series.hpp"
#include "scene/packing_stats.hpp"
#include "scene/target_outcome.hpp"

namespace dem::io {

inline constexpr const char* kRunFormat = "shear3d-run";
inline constexpr std::int64_t kRunFormatVersion = 3;

struct RunProfile {
  std::vector<double> centers;  // r (surface) or h (axial) bin centres, d
  std::vector<double> omega, omega_err, count;
  std::vector<double> omega_err_fixed;  // the fixed-block error, for comparison
  std::vector<double> tau_int, plateau; // tau; 1/0
};

// What figure code needs back from a run file.
struct RunFileData {
  std::int64_t format_version = 0;
  std::string code_revision;
  std::uint64_t seed = 0;
  std::string config_json;  // /parameters/config
  std::string spec_text;    // /parameters/spec
  std::vector<double> r_edges, h_edges;
  std::size_t n_r = 0, n_h = 0;
  std::vector<double> omega, omega_err, count, packing_fraction;  // [h][r] flattened, row = height bin
  std::vector<double> omega_err_fixed, omega_tau_int, omega_plateau;  // [h][r]
  RunProfile surface, axial;
  double surface_depth = 0.0, axis_radius = 0.0;
  scene::PackingStats packing;
  measure::HeightProfileResult heights;  // /profiles/height
  double drive_torque = 0.0, drive_torque_err = 0.0, drive_torque_err_fixed = 0.0, drive_torque_tau_int = 0.0;
  double drive_torque_plateau = 0.0;
  long samples = 0, blocks = 0;
  double sample_interval = 0.0;  // tau
  std::string run_id, initial;
  double wall_s = 0.0;
  double cpu_s = 0.0;               // NaN in files written before it was recorded
  double particle_steps_per_s = 0.0;  // driven stages
  std::int64_t resumed_from_step = -1;
  std::int64_t processes = 1;     // absent before it was recorded: 1
  double settle_wall_s = NAN, settle_cpu_s = NAN;  // /settle: the pack's (or settling's) cost, if recorded
  scene::TargetOutcome target;  // /target, if the run averaged to a target (observable empty otherwise)
  measure::ObservableSeries observables;  // /observables (no columns: not recorded)
};

// Throws std::runtime_error if the file is not a shear3d run file of this version (a format 1 file: "written
// by an older shear3d, re-run it").
RunFileData read_run_file(const std::filesystem::path& path);
// Only its driven stages' particle-steps/s (the root attribute), for the batch's ETA: no fields read.
double read_run_speed(const std::filesystem::path& path);

}  // namespace dem::io
