// The run file: one HDF5 file per split-bottom cell run holding the measured fields and everything
// needed to reproduce and judge them. Written atomically (temp file + rename), so a file at the final
// path is always complete. Reduced units throughout: d (length), m, g; sqrt(d/g) (time tau).
//
// Layout (format "shear3d-run", format_version 2). Arrays are float64, [n_h][n_r] is row-major with
// one row per height bin; empty bins hold NaN. Integers are int64 unless noted.
// Errors: `*_err` is the standard error from the blocking analysis (engine/measure/blocking.hpp), per bin at
// the block length where the blocked error stops growing; `*_err_fixed` the one from protocol.blocks fixed
// blocks (the estimate before format 2, kept for comparison: too small where a bin's correlation time is
// not much shorter than a block). `*tau_int` is the integrated autocorrelation time (tau) in the convention
// var(mean) = 2 tau_int var(sample) / T over the averaging time T (white noise: sample_interval / 2);
// `*plateau` 1 where the blocking found its plateau, 0 where not (its error is then the largest blocked one,
// and tau_int a lower bound) or the bin is empty. Files of older formats are refused (re-run them).
//   /                  attrs  format = "shear3d-run", format_version = 3, code_revision, seed (uint64),
//                             started_utc, finished_utc (ISO 8601 strings), wall_s (s, whole run),
//                             cpu_s (s, CPU time of the writing process over the run; absent before 2026-12),
//                             processes (MPI processes sharing the run; absent before 2026-12),
//                             particle_steps_per_s (driven stages), effects (active physics),
//                             command_line, neighbor_builds, resumed_from_step (-1: not resumed),
//                             run_id (hash of the resolved physics), initial (where the grains came
//                             from: "settle", "pack <id> (<file>)", "state <file> ...", "lammps <file>")
//   /parameters        attrs  every CellConfig field by name (split_radius, outer_radius, fill_height,
//                             bottom_diameter, bottom (string), floor (0/1), diameter, polydispersity, normal_law (string),
//                             k_n, k_t, gamma_n, gamma_t, mu, mu_wall, omega, gravity, dt, skin,
//                             sort_every_rebuilds, guard_max_overlap_ratio, guard_max_speed,
//                             guard_escape_margin, settle_ke_threshold, settle_max_time,
//                             settle_check_interval, transient_time, average_time, sample_interval,
//                             blocks, bin_dr, bin_dh, surface_depth, axis_radius, snapshot_interval, energy_budget (0/1),
//                             seed (uint64)); units as in scene/cell_config.hpp
//   /parameters/spec   string: the resolved spec text; attr path (the spec file it came from)
//   /parameters/config string: the CellConfig as a JSON object, every field, with nested "contact"
//                             and "guard" objects
//   /bins/r_edges      [n_r + 1] radial bin edges, d
//   /bins/h_edges      [n_h + 1] height bin edges, d, from the top of the bottom layer
//   /field/omega       [n_h][n_r] azimuthal angular velocity, unit "sqrt(g/d)"
//   /field/omega_err   [n_h][n_r] its standard error (blocking), "sqrt(g/d)"
//   /field/omega_err_fixed [n_h][n_r] its standard error from the fixed blocks, "sqrt(g/d)"
//   /field/omega_tau_int [n_h][n_r] integrated autocorrelation time, "tau"
//   /field/omega_plateau [n_h][n_r] 1/0, "1"
//   /field/count       [n_h][n_r] mean grains per bin per sample, "grains per sample"
//   /field/packing_fraction [n_h][n_r] centre-counted, "1"
//   /profiles/surface  attrs surface_height (top of the surface layer: min(H, highest centre), d),
//                            surface_depth (d): the layer is [surface_height - surface_depth, surface_height]
//                      r_centers [n_r] (d), omega, omega_err, omega_err_fixed [n_r] (sqrt(g/d)),
//                      tau_int [n_r] (tau), plateau [n_r] (1), count [n_r]
//   /profiles/axial    attrs axis_radius (d)
//                      h_centers [n_h] (d), omega, omega_err, omega_err_fixed [n_h] (sqrt(g/d)),
//                      tau_int [n_h] (tau), plateau [n_h] (1), count [n_h]
//   /profiles/height   attrs free_surface_height (H_m: where phi(h) falls to half its bulk value, d),
//                            bulk_fraction (phi's mean over the middle half of the pack)
//                      phi_edges [n + 1] (d, 0.05 d slices from h = 0), phi [n] (1: exact slices of the
//                      mobile grains over pi R_out^2); density_edges [m + 1] (d, 0.1 d from h = -1 d),
//                      density [m] (grain centres per d^3 at r < R_out - 1 d): measure/height_profile.hpp
//   /packing           attrs mobile, frozen, bulk_fraction (1), surface_height (H_s = grain volume /
//                            (bulk fraction x cell area), d; rough in packs a few grains deep), top_centre (d)
//   /energy            attrs (output.energy_budget only; sim/energy_budget.hpp), m g d over the driven
//                             stages: drive_work, damping, sliding, stiffness, kinetic_change,
//                             gravity_change, elastic_change, kinetic_end, elastic_end, residual
//                             (= drive_work + stiffness - damping - sliding - the three changes), steps
//   /settle            attrs time (tau), ke_per_grain (m g d); wall_s, cpu_s (s) of building and settling
//   /h5md, /observables (output.observables_interval > 0): H5MD 1.1's root group and the driven stages'
//                             time series, io/observables_file.hpp (names and units: measure/observables.hpp)
//                            the pack the run was cut from, where the pack recorded them
//   /target            attrs observable, target, reached (the within-run error at the end), met (1/0),
//                            averaged_time (tau), extra_wall_s (s past protocol.average_time): only in
//                            runs with protocol.target_error
//   /drive             attrs torque, torque_err, torque_err_fixed (m g d, on the rotating disk),
//                            torque_tau_int (tau), torque_plateau (1/0)
//   /measurement       attrs samples, blocks (the fixed ones), sample_interval (tau, as stepped)
//   /timing/<stage>    attrs index (stage order), steps, wall_s (s), particle_steps_per_s;
//                      '/' in a stage name becomes '_'
// Every dataset carries a `unit` attribute.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/run_file_data.hpp"
#include "scene/cell_run.hpp"

namespace dem::io {

struct RunMetadata {
  std::string code_revision, spec_text, spec_path, command_line, started_utc, finished_utc;
  std::uint64_t seed = 0;
  std::string run_id;  // hash of the resolved physics (spec::ResolvedSpec::run_id)
  std::string initial; // where the grains came from ("settle", "pack <id> (<file>)", ...)
  int processes = 1;    // MPI processes the run was shared among (cpu_s is the first one's)
};

// Throws std::runtime_error if the result's arrays are inconsistent with its bins (nothing is written
// then) or on any I/O failure (nothing is left at `path`; an older file there is kept).
void write_run_file(const std::filesystem::path& path, const scene::CellRunResult& result, const RunMetadata& meta);

}  // namespace dem::io
