// Run files round-trip bit for bit (NaN included) with every field and cost, and are written atomically:
// no temp file left, an old file replaced whole, and kept when a write fails.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/run_file.hpp"
#include "support/io_fixture.hpp"
#include "support/synthetic_run.hpp"

namespace {

namespace fs = std::filesystem;
using dem::test::IoTest;
using dem::test::kNh;
using dem::test::kNr;
using dem::test::kSeed;
using dem::test::same_bits;
using dem::test::synthetic_meta;
using dem::test::synthetic_result;

TEST_F(IoTest, RunFileRoundTripsBitForBit) {
  const auto r = synthetic_result();
  const auto meta = synthetic_meta();
  const fs::path path = dir_ / "run.h5";
  dem::io::write_run_file(path, r, meta);
  const auto d = dem::io::read_run_file(path);

  EXPECT_EQ(d.format_version, 3);
  EXPECT_EQ(d.code_revision, meta.code_revision);
  EXPECT_EQ(d.seed, kSeed);
  EXPECT_EQ(d.spec_text, meta.spec_text);
  EXPECT_EQ(d.n_r, kNr);
  EXPECT_EQ(d.n_h, kNh);
  EXPECT_TRUE(same_bits(d.r_edges, r.omega.r_edges));
  EXPECT_TRUE(same_bits(d.h_edges, r.omega.h_edges));
  EXPECT_TRUE(same_bits(d.omega, r.omega.omega));
  EXPECT_TRUE(same_bits(d.omega_err, r.omega.omega_err));
  EXPECT_TRUE(same_bits(d.omega_err_fixed, r.omega.omega_err_fixed));
  EXPECT_TRUE(same_bits(d.omega_tau_int, r.omega.omega_tau_int));
  EXPECT_TRUE(same_bits(d.omega_plateau, r.omega.omega_plateau));
  EXPECT_TRUE(same_bits(d.count, r.omega.count));
  EXPECT_TRUE(same_bits(d.packing_fraction, r.omega.packing_fraction));
  EXPECT_TRUE(std::isnan(d.omega[2]) && std::isnan(d.omega[5]));
  EXPECT_TRUE(same_bits(d.surface.centers, {0.25, 0.75, 1.25}));
  EXPECT_TRUE(same_bits(d.surface.omega, r.omega.surface_omega));
  EXPECT_TRUE(same_bits(d.surface.omega_err, r.omega.surface_err));
  EXPECT_TRUE(same_bits(d.surface.omega_err_fixed, r.omega.surface_err_fixed));
  EXPECT_TRUE(same_bits(d.surface.tau_int, r.omega.surface_tau_int));
  EXPECT_TRUE(same_bits(d.surface.plateau, r.omega.surface_plateau));
  EXPECT_TRUE(same_bits(d.surface.count, r.omega.surface_count));
  EXPECT_TRUE(same_bits(d.axial.centers, {0.25, 0.75}));
  EXPECT_TRUE(same_bits(d.axial.omega, r.omega.axial_omega));
  EXPECT_TRUE(same_bits(d.axial.omega_err, r.omega.axial_err));
  EXPECT_TRUE(same_bits(d.axial.omega_err_fixed, r.omega.axial_err_fixed));
  EXPECT_TRUE(same_bits(d.axial.tau_int, r.omega.axial_tau_int));
  EXPECT_TRUE(same_bits(d.axial.plateau, r.omega.axial_plateau));
  EXPECT_TRUE(same_bits(d.axial.count, r.omega.axial_count));
  EXPECT_EQ(d.surface_depth, r.config.surface_depth);
  EXPECT_EQ(d.axis_radius, r.config.axis_radius);
  EXPECT_EQ(d.packing.mobile, r.packing.mobile);
  EXPECT_EQ(d.packing.frozen, r.packing.frozen);
  EXPECT_EQ(d.packing.bulk_fraction, r.packing.bulk_fraction);
  EXPECT_EQ(d.packing.surface_height, r.packing.surface_height);
  EXPECT_EQ(d.packing.top_centre, r.packing.top_centre);
  EXPECT_EQ(d.drive_torque, r.omega.drive_torque);
  EXPECT_EQ(d.drive_torque_err, r.omega.drive_torque_err);
  EXPECT_EQ(d.drive_torque_err_fixed, r.omega.drive_torque_err_fixed);
  EXPECT_EQ(d.drive_torque_tau_int, r.omega.drive_torque_tau_int);
  EXPECT_EQ(d.drive_torque_plateau, r.omega.drive_torque_plateau);
  EXPECT_EQ(d.heights.phi_edges, r.omega.heights.phi_edges);
  EXPECT_EQ(d.heights.phi, r.omega.heights.phi);
  EXPECT_EQ(d.heights.density_edges, r.omega.heights.density_edges);
  EXPECT_EQ(d.heights.density, r.omega.heights.density);
  EXPECT_EQ(d.heights.bulk_fraction, r.omega.heights.bulk_fraction);
  EXPECT_EQ(d.heights.free_surface_height, r.omega.heights.free_surface_height);
  EXPECT_EQ(d.sample_interval, 0.1);
  EXPECT_EQ(d.samples, 500);
  EXPECT_EQ(d.blocks, 10);

  // The config JSON holds every field, contact and guard parameters nested.
  const auto j = nlohmann::json::parse(d.config_json);
  EXPECT_EQ(j.at("split_radius").get<double>(), 7.5);
  EXPECT_EQ(j.at("floor").get<bool>(), false);
  EXPECT_EQ(j.at("blocks").get<int>(), 7);
  EXPECT_EQ(j.at("seed").get<std::uint64_t>(), kSeed);
  EXPECT_EQ(j.at("contact").at("normal_law").get<std::string>(), "hooke");
  EXPECT_EQ(j.at("contact").at("k_n").get<double>(), 1.25e5);
  EXPECT_EQ(j.at("contact").at("mu_wall").get<double>(), 0.25);
  EXPECT_EQ(j.at("guard").at("max_speed").get<double>(), 12.5);
  EXPECT_EQ(j.size(), 34u);  // top-level fields incl. the two nested objects
  EXPECT_EQ(j.at("observables_interval").get<double>(), 0.5);
  EXPECT_EQ(j.at("energy_budget").get<bool>(), false);
  EXPECT_EQ(j.at("contact").size(), 9u);
  EXPECT_EQ(j.at("contact").at("tangential").get<std::string>(), "spring");
  EXPECT_EQ(j.at("contact").at("precision").get<std::string>(), "double");
  EXPECT_EQ(j.at("target_observable").get<std::string>(), "");
  EXPECT_EQ(j.at("guard").size(), 3u);
  // Not averaged to a target, no settling cost recorded: absent, read back as such.
  EXPECT_TRUE(d.target.observable.empty());
  EXPECT_TRUE(std::isnan(d.settle_cpu_s));
}

// The costs and the target outcome a study reads back: cpu_s, processes, the pack's settling cost, /target.
TEST_F(IoTest, RunFileRecordsCostsAndTheTargetOutcome) {
  auto r = synthetic_result();
  r.cpu_s = 12.25;
  r.settle.wall_s = 3.5, r.settle.cpu_s = 3.25;
  r.target = {"R_c_over_Rs", 0.005, 0.0045, true, 170.0, 42.0};
  auto meta = synthetic_meta();
  meta.processes = 4;
  const fs::path path = dir_ / "costs.h5";
  dem::io::write_run_file(path, r, meta);
  const auto d = dem::io::read_run_file(path);
  EXPECT_EQ(d.cpu_s, 12.25);
  EXPECT_EQ(d.processes, 4);
  EXPECT_EQ(d.settle_wall_s, 3.5);
  EXPECT_EQ(d.settle_cpu_s, 3.25);
  EXPECT_EQ(d.target.observable, "R_c_over_Rs");
  EXPECT_EQ(d.target.target, 0.005);
  EXPECT_EQ(d.target.reached, 0.0045);
  EXPECT_TRUE(d.target.met);
  EXPECT_EQ(d.target.averaged_time, 170.0);
  EXPECT_EQ(d.target.extra_wall_s, 42.0);
}

TEST_F(IoTest, RunFileWriteLeavesNoTempAndReplacesAnOldFile) {
  const fs::path path = dir_ / "nested" / "deeper" / "run.h5";  // parent directories are created
  dem::io::write_run_file(path, synthetic_result(), synthetic_meta("first"));
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(has_temp_files());
  dem::io::write_run_file(path, synthetic_result(), synthetic_meta("second"));
  EXPECT_EQ(dem::io::read_run_file(path).code_revision, "second");
  EXPECT_FALSE(has_temp_files());

  // A file of any content at the final path is replaced whole.
  const fs::path junk = dir_ / "junk.h5";
  std::ofstream(junk) << "not an HDF5 file";
  dem::io::write_run_file(junk, synthetic_result(), synthetic_meta("third"));
  EXPECT_EQ(dem::io::read_run_file(junk).code_revision, "third");
}

TEST_F(IoTest, FailedRunFileWriteKeepsTheOldFile) {
  const fs::path path = dir_ / "run.h5";
  dem::io::write_run_file(path, synthetic_result(), synthetic_meta("good"));
  auto bad = synthetic_result();
  bad.omega.omega.pop_back();  // no longer [n_h][n_r]
  EXPECT_THROW(dem::io::write_run_file(path, bad, synthetic_meta("bad")), std::runtime_error);
  auto dup = synthetic_result();
  dup.stages.push_back(dup.stages.front());  // fails half-way through the write
  EXPECT_THROW(dem::io::write_run_file(path, dup, synthetic_meta("dup")), std::runtime_error);
  EXPECT_EQ(dem::io::read_run_file(path).code_revision, "good");
  EXPECT_FALSE(has_temp_files());
}

}  // namespace
