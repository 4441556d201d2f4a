// A synthetic run for the run-file tests (tests/unit/test_io_run_file*.cpp): 2 height bins x 3 radial
// bins, every field set, with NaN, -0, inf, a denormal and 1/3 among its values to catch any conversion.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "io/run_file.hpp"

namespace dem::test {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Its bins: radial, height.
inline constexpr std::size_t kNr = 3, kNh = 2;
inline constexpr std::uint64_t kSeed = 0xFEDCBA9876543210ull;  // above INT64_MAX: must stay unsigned

// The run's results.
inline dem::scene::CellRunResult synthetic_result() {
  dem::scene::CellRunResult r;
  r.config.split_radius = 7.5;
  r.config.outer_radius = 9.75;
  r.config.floor = false;
  r.config.contact.normal_law = "hooke";
  r.config.contact.k_n = 1.25e5;
  r.config.contact.mu_wall = 0.25;
  r.config.guard.max_speed = 12.5;
  r.config.blocks = 7;
  r.config.seed = kSeed;
  auto& o = r.omega;
  o.r_edges = {0.0, 0.5, 1.0, 1.5};
  o.h_edges = {0.0, 0.5, 1.0};
  // Row = height bin. NaN for empty bins; also -0, inf, a denormal and 1/3 to catch any conversion.
  o.omega = {0.014, 0.01 / 3.0, kNaN, -0.0, std::numeric_limits<double>::denorm_min(), kNaN};
  o.omega_err = {1e-4, 2e-4, kNaN, 3e-4, kInf, kNaN};
  o.omega_err_fixed = {0.5e-4, 1.5e-4, kNaN, 2.5e-4, 1.0 / 3.0, kNaN};
  o.omega_tau_int = {0.05, 1.25, kNaN, 7.5, -0.0, kNaN};
  o.omega_plateau = {1.0, 0.0, 0.0, 1.0, 1.0, 0.0};
  o.count = {4.5, 3.25, 0.0, 2.0, 1.0, 0.0};
  o.packing_fraction = {0.58, 0.57, 0.0, 0.59, 0.6, 0.0};
  o.surface_omega = {0.013, kNaN, 0.001};
  o.surface_err = {1e-5, kNaN, 2e-5};
  o.surface_err_fixed = {0.75e-5, kNaN, 1.25e-5};
  o.surface_tau_int = {2.5, kNaN, 0.125};
  o.surface_plateau = {1.0, 0.0, 0.0};
  o.surface_count = {1.5, 0.0, 2.5};
  o.surface_height = 4.25;
  o.axial_omega = {0.014, kNaN};
  o.axial_err = {3e-5, kNaN};
  o.axial_err_fixed = {2e-5, kNaN};
  o.axial_tau_int = {3.75, kNaN};
  o.axial_plateau = {0.0, 0.0};
  o.axial_count = {0.75, 0.0};
  o.drive_torque = -12.5;
  o.drive_torque_err = 0.125;
  o.drive_torque_err_fixed = 0.0625;
  o.drive_torque_tau_int = 0.375;
  o.drive_torque_plateau = 1.0;
  o.sample_interval = 0.1;
  o.heights.phi_edges = {0.0, 0.05, 0.1};
  o.heights.phi = {0.61, 0.3};
  o.heights.density_edges = {-1.0, -0.9, -0.8, -0.7};
  o.heights.density = {0.0, 0.25, 1.5};
  o.heights.bulk_fraction = 0.61;
  o.heights.free_surface_height = 0.0833;
  o.samples = 500;
  o.blocks = 10;
  r.packing = {1234, 321, 0.585, 3.875, 4.4375};
  r.settle = {12.5, 3.0e-6};
  r.stages = {{"build+settle", 125000, 10.5, 0.0}, {"transient", 200000, 20.25, 1.5e6}, {"average", 500000, 50.0, 1.6e6}};
  r.effects = "hertz normal, tangential spring, rotating bottom";
  r.neighbor_builds = 4321;
  r.wall_s = 81.0;
  r.particle_steps_per_s = 1.55e6;
  return r;
}

// How it was made (with the code revision given).
inline dem::io::RunMetadata synthetic_meta(const std::string& revision = "v0.1-3-gabcdef123456") {
  return {revision, "[cell]\nsplit_radius = 7.5  # d\n", "specs/cell.toml", "shear3d run specs/cell.toml",
          "2024-01-02T03:04:05Z", "2024-01-02T03:05:26Z", kSeed, "0123456789abcdef", "settle"};
}

}  // namespace dem::test
