// The run file's layout is what the header says, checked with the raw HDF5 C API independently of our
// reader; a file of an older format is refused with a hint to re-run.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/run_file.hpp"
#include "support/io_fixture.hpp"
#include "support/raw_hdf5.hpp"
#include "support/synthetic_run.hpp"

namespace {

namespace fs = std::filesystem;
using dem::test::IoTest;
using dem::test::kNh;
using dem::test::kNr;
using dem::test::kSeed;
using dem::test::Raw;
using dem::test::raw_attr;
using dem::test::raw_attr_string;
using dem::test::raw_dims;
using dem::test::raw_doubles;
using dem::test::same_bits;
using dem::test::synthetic_meta;
using dem::test::synthetic_result;

TEST_F(IoTest, RunFileLayoutSeenThroughRawHdf5) {
  const auto r = synthetic_result();
  const fs::path path = dir_ / "run.h5";
  dem::io::write_run_file(path, r, synthetic_meta());

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Raw file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(file.id, 0);
  std::size_t size = 0;
  EXPECT_EQ(raw_attr_string(file.id, "/", "format", &size), "shear3d-run");
  EXPECT_EQ(size, std::string("shear3d-run").size() + 1);  // strlen + 1: the NUL is stored
  EXPECT_EQ(raw_attr<long long>(file.id, "/", "format_version", H5T_NATIVE_LLONG), 3);
  EXPECT_EQ(raw_attr<unsigned long long>(file.id, "/", "seed", H5T_NATIVE_ULLONG), kSeed);
  EXPECT_EQ(raw_attr<long long>(file.id, "/", "neighbor_builds", H5T_NATIVE_LLONG), 4321);
  EXPECT_EQ(raw_attr_string(file.id, "/", "effects"), r.effects);
  EXPECT_EQ(raw_attr_string(file.id, "/", "command_line"), "shear3d run specs/cell.toml");
  EXPECT_EQ(raw_attr<double>(file.id, "/", "wall_s", H5T_NATIVE_DOUBLE), 81.0);

  EXPECT_EQ(raw_dims(file.id, "/field/omega"), (std::vector<hsize_t>{kNh, kNr}));
  EXPECT_EQ(raw_dims(file.id, "/field/packing_fraction"), (std::vector<hsize_t>{kNh, kNr}));
  EXPECT_EQ(raw_dims(file.id, "/bins/r_edges"), (std::vector<hsize_t>{kNr + 1}));
  EXPECT_TRUE(same_bits(raw_doubles(file.id, "/field/omega"), r.omega.omega));
  EXPECT_EQ(raw_attr_string(file.id, "/field/omega", "unit"), "sqrt(g/d)");
  EXPECT_EQ(raw_attr_string(file.id, "/field/count", "unit"), "grains per sample");
  EXPECT_EQ(raw_attr_string(file.id, "/field/packing_fraction", "unit"), "1");
  // The errors of both estimates, the correlation times and the plateau flags, with their units.
  for (const char* path : {"/field/omega_err", "/field/omega_err_fixed", "/field/omega_tau_int", "/field/omega_plateau"})
    EXPECT_EQ(raw_dims(file.id, path), (std::vector<hsize_t>{kNh, kNr})) << path;
  EXPECT_TRUE(same_bits(raw_doubles(file.id, "/field/omega_err_fixed"), r.omega.omega_err_fixed));
  EXPECT_TRUE(same_bits(raw_doubles(file.id, "/field/omega_tau_int"), r.omega.omega_tau_int));
  EXPECT_TRUE(same_bits(raw_doubles(file.id, "/field/omega_plateau"), r.omega.omega_plateau));
  EXPECT_TRUE(same_bits(raw_doubles(file.id, "/profiles/surface/tau_int"), r.omega.surface_tau_int));
  EXPECT_TRUE(same_bits(raw_doubles(file.id, "/profiles/axial/omega_err_fixed"), r.omega.axial_err_fixed));
  EXPECT_TRUE(same_bits(raw_doubles(file.id, "/profiles/axial/plateau"), r.omega.axial_plateau));
  for (const char* path : {"/field/omega_err", "/field/omega_err_fixed", "/profiles/surface/omega_err_fixed",
                           "/profiles/axial/omega_err_fixed"})
    EXPECT_EQ(raw_attr_string(file.id, path, "unit"), "sqrt(g/d)") << path;
  for (const char* path : {"/field/omega_tau_int", "/profiles/surface/tau_int", "/profiles/axial/tau_int"})
    EXPECT_EQ(raw_attr_string(file.id, path, "unit"), "tau") << path;
  for (const char* path : {"/field/omega_plateau", "/profiles/surface/plateau", "/profiles/axial/plateau"})
    EXPECT_EQ(raw_attr_string(file.id, path, "unit"), "1") << path;
  EXPECT_EQ(raw_attr<double>(file.id, "/drive", "torque_err", H5T_NATIVE_DOUBLE), 0.125);
  EXPECT_EQ(raw_attr<double>(file.id, "/drive", "torque_err_fixed", H5T_NATIVE_DOUBLE), 0.0625);
  EXPECT_EQ(raw_attr<double>(file.id, "/drive", "torque_tau_int", H5T_NATIVE_DOUBLE), 0.375);
  EXPECT_EQ(raw_attr<double>(file.id, "/measurement", "sample_interval", H5T_NATIVE_DOUBLE), 0.1);

  EXPECT_EQ(raw_attr<double>(file.id, "/parameters", "k_n", H5T_NATIVE_DOUBLE), 1.25e5);
  EXPECT_EQ(raw_attr<double>(file.id, "/parameters", "split_radius", H5T_NATIVE_DOUBLE), 7.5);
  EXPECT_EQ(raw_attr<double>(file.id, "/parameters", "guard_max_speed", H5T_NATIVE_DOUBLE), 12.5);
  EXPECT_EQ(raw_attr<long long>(file.id, "/parameters", "floor", H5T_NATIVE_LLONG), 0);
  EXPECT_EQ(raw_attr_string(file.id, "/parameters", "normal_law"), "hooke");
  EXPECT_EQ(raw_attr_string(file.id, "/parameters/spec", "path"), "specs/cell.toml");
  EXPECT_EQ(raw_attr<double>(file.id, "/profiles/surface", "surface_height", H5T_NATIVE_DOUBLE), 4.25);
  EXPECT_EQ(raw_attr<double>(file.id, "/profiles/axial", "axis_radius", H5T_NATIVE_DOUBLE), 1.0);
  EXPECT_EQ(raw_attr<long long>(file.id, "/packing", "mobile", H5T_NATIVE_LLONG), 1234);
  EXPECT_EQ(raw_attr<double>(file.id, "/settle", "ke_per_grain", H5T_NATIVE_DOUBLE), 3.0e-6);
  EXPECT_EQ(raw_attr<double>(file.id, "/drive", "torque", H5T_NATIVE_DOUBLE), -12.5);
  EXPECT_EQ(raw_attr<long long>(file.id, "/measurement", "samples", H5T_NATIVE_LLONG), 500);
  EXPECT_EQ(raw_attr<long long>(file.id, "/timing/transient", "steps", H5T_NATIVE_LLONG), 200000);
  EXPECT_EQ(raw_attr<long long>(file.id, "/timing/average", "index", H5T_NATIVE_LLONG), 2);
  EXPECT_EQ(raw_attr<double>(file.id, "/timing/build+settle", "wall_s", H5T_NATIVE_DOUBLE), 10.5);
}

TEST_F(IoTest, RunFileOfFormatOneIsRefusedWithAReRunHint) {
  // A format 1 file (fixed-block errors only) must not be read as if it had the blocking errors.
  const fs::path path = dir_ / "run.h5";
  dem::io::write_run_file(path, synthetic_result(), synthetic_meta());
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Raw file{H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(file.id, 0);
    Raw a{H5Aopen_by_name(file.id, "/", "format_version", H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    const long long one = 1;
    ASSERT_GE(H5Awrite(a.id, H5T_NATIVE_LLONG, &one), 0);
  }
  try {
    (void)dem::io::read_run_file(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("written by an older shear3d, re-run it"), std::string::npos) << m;
    EXPECT_NE(m.find("format_version 1"), std::string::npos) << m;
  }
}

}  // namespace
