// The I/O layer: run files round-trip bit for bit (NaN included), their layout is what the header says
// (checked with the raw HDF5 C API, independently of our reader), output is atomic, and H5MD snapshots
// are id-ordered with hard-linked step/time and a HyperSlab XDMF sidecar.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/h5_file.hpp"
#include "io/run_file.hpp"
#include "io/snapshot_writer.hpp"
#include "io/text_file.hpp"

namespace {

namespace fs = std::filesystem;
using dem::Vec3;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A fresh directory per test, removed afterwards.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("shear3d_test_io_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }
  bool has_temp_files() const {
    for (const auto& n : listing())
      if (n.find(".tmp.") != std::string::npos) return true;
    return false;
  }

  fs::path dir_;
};

::testing::AssertionResult same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes " << a.size() << " vs " << b.size();
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::bit_cast<std::uint64_t>(a[k]) != std::bit_cast<std::uint64_t>(b[k]))
      return ::testing::AssertionFailure() << "element " << k << ": " << a[k] << " vs " << b[k];
  return ::testing::AssertionSuccess();
}

// --- raw HDF5 C API, independent of dem::io ---

struct Raw {
  hid_t id;
  herr_t (*closer)(hid_t);
  ~Raw() {
    if (id >= 0) closer(id);
  }
};

std::vector<hsize_t> raw_dims(hid_t file, const char* path) {
  Raw ds{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  Raw space{H5Dget_space(ds.id), H5Sclose};
  std::vector<hsize_t> d(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.id)));
  H5Sget_simple_extent_dims(space.id, d.data(), nullptr);
  return d;
}

std::vector<double> raw_doubles(hid_t file, const char* path) {
  Raw ds{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  Raw space{H5Dget_space(ds.id), H5Sclose};
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
  EXPECT_GE(H5Dread(ds.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  return v;
}

std::vector<long long> raw_ints(hid_t file, const char* path) {
  Raw ds{H5Dopen2(file, path, H5P_DEFAULT), H5Dclose};
  Raw space{H5Dget_space(ds.id), H5Sclose};
  std::vector<long long> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id)));
  EXPECT_GE(H5Dread(ds.id, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << path;
  return v;
}

// A scalar fixed-length string attribute; also reports the stored type size.
std::string raw_attr_string(hid_t file, const char* object, const char* name, std::size_t* type_size = nullptr) {
  Raw a{H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  Raw type{H5Aget_type(a.id), H5Tclose};
  EXPECT_EQ(H5Tget_class(type.id), H5T_STRING);
  EXPECT_LE(H5Tis_variable_str(type.id), 0);
  const std::size_t size = H5Tget_size(type.id);
  if (type_size != nullptr) *type_size = size;
  std::string buf(size, '\0');
  EXPECT_GE(H5Aread(a.id, type.id, buf.data()), 0);
  return buf.substr(0, buf.find('\0'));
}

template <class T>
T raw_attr(hid_t file, const char* object, const char* name, hid_t mem_type) {
  Raw a{H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  T v{};
  EXPECT_GE(H5Aread(a.id, mem_type, &v), 0) << object << "@" << name;
  return v;
}

H5O_info_t raw_object_info(hid_t file, const char* path) {
  H5O_info_t info{};
  EXPECT_GE(H5Oget_info_by_name2(file, path, &info, H5O_INFO_BASIC, H5P_DEFAULT), 0) << path;
  return info;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + what.size())) ++n;
  return n;
}

// --- a synthetic run: 2 height bins x 3 radial bins ---

constexpr std::size_t kNr = 3, kNh = 2;
constexpr std::uint64_t kSeed = 0xFEDCBA9876543210ull;  // above INT64_MAX: must stay unsigned

dem::scene::CellRunResult synthetic_result() {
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

dem::io::RunMetadata synthetic_meta(const std::string& revision = "v0.1-3-gabcdef123456") {
  return {revision, "[cell]\nsplit_radius = 7.5  # d\n", "specs/cell.toml", "shear3d run specs/cell.toml",
          "2024-01-02T03:04:05Z", "2024-01-02T03:05:26Z", kSeed, "0123456789abcdef", "settle"};
}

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
  EXPECT_EQ(j.size(), 32u);  // top-level fields incl. the two nested objects
  EXPECT_EQ(j.at("contact").size(), 8u);
  EXPECT_EQ(j.at("contact").at("tangential").get<std::string>(), "spring");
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

TEST_F(IoTest, AveragingCheckpointOfAnOlderShear3dIsRefused) {
  // A mid-average checkpoint without the blocking accumulators (no /field/accumulators: an older
  // shear3d) cannot be continued: reading it fails, and a run then starts afresh as for any unreadable
  // checkpoint. One outside the averaging stage (a transient checkpoint, a pack) still reads.
  dem::scene::CellCheckpoint k;
  k.field.field.blocking.shift = {0.5};
  k.field.field.blocking.shift_set = {1};
  for (const char* stage : {"average", "transient"}) {
    k.stage = stage;
    const fs::path file = dir_ / (std::string(stage) + ".h5");
    dem::io::write_cell_checkpoint(file, k);
    const auto back = dem::io::read_cell_checkpoint(file);
    EXPECT_TRUE(same_bits(back.field.field.blocking.shift, {0.5}));
    {
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      Raw f{H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
      ASSERT_GE(f.id, 0);
      ASSERT_GE(H5Adelete_by_name(f.id, "/field", "accumulators", H5P_DEFAULT), 0);
    }
    if (k.stage == "average") {
      try {
        (void)dem::io::read_cell_checkpoint(file);
        ADD_FAILURE() << "no exception";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("older shear3d"), std::string::npos) << e.what();
      }
    } else {
      EXPECT_NO_THROW((void)dem::io::read_cell_checkpoint(file));
    }
  }
}

TEST_F(IoTest, UnreadableCheckpointIsAnInputErrorNamingFileAndObject) {
  // Found by the checkpoint fuzzer (tests/fuzz): HDF5's errors (a truncated file, a missing attribute, a
  // dataset of strings) and the reader's own left read_cell_checkpoint as std::runtime_errors, so
  // `shear3d export-lammps` exited 1, not 2 (bad input). Each is now an InputError naming the file and
  // the dataset or attribute.
  dem::scene::CellCheckpoint k;
  k.stage = "final";
  k.sim.particles.add({0.0, 0.0, 1.0}, {}, 1.0, dem::Family::mobile, 0);
  const fs::path file = dir_ / "state.h5";
  auto message = [&] {
    try {
      (void)dem::io::read_cell_checkpoint(file);
    } catch (const dem::InputError& e) {
      return std::string(e.what());
    } catch (const std::exception& e) {
      return std::string("not an InputError: ") + e.what();
    }
    return std::string("accepted");
  };
  dem::io::write_cell_checkpoint(file, k);
  const auto size = fs::file_size(file);
  fs::resize_file(file, size / 2);
  EXPECT_EQ(message().rfind("HDF5 (" + file.string() + "): cannot open file", 0), 0u) << message();
  dem::io::write_cell_checkpoint(file, k);
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Raw f{H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(H5Adelete_by_name(f.id, "/protocol", "settle_time", H5P_DEFAULT), 0);
  }
  EXPECT_NE(message().find("cannot open attribute 'settle_time' of '/protocol'"), std::string::npos) << message();
  dem::io::write_cell_checkpoint(file, k);
  {
    Raw f{H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(H5Ldelete(f.id, "/particles/mass", H5P_DEFAULT), 0);
  }
  EXPECT_EQ(message(), file.string() + ": dataset '/particles/mass' has 0 rows, but attribute 'grains' of '/particles' says 1 (missing?)");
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

TEST_F(IoTest, AtomicPathWithoutCommitLeavesNothing) {
  const fs::path final_path = dir_ / "sub" / "out.dat";
  fs::path temp;
  {
    dem::io::AtomicPath a(final_path);
    temp = a.temp();
    EXPECT_EQ(temp.parent_path(), final_path.parent_path());
    EXPECT_EQ(temp.filename().string(), "out.dat.tmp." + std::to_string(::getpid()));
    EXPECT_TRUE(fs::is_directory(final_path.parent_path()));
    std::ofstream(temp) << "half-written";
    EXPECT_TRUE(fs::exists(temp));
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(final_path));

  {
    dem::io::AtomicPath a(final_path);
    std::ofstream(a.temp()) << "complete";
    a.commit();
    EXPECT_TRUE(a.committed());
    EXPECT_THROW(a.commit(), std::runtime_error);
  }
  EXPECT_EQ(slurp(final_path), "complete");
  EXPECT_FALSE(has_temp_files());
}

TEST_F(IoTest, TextOutputsAreAtomicAndUnchangedTextLeavesTheFileAlone) {
  const fs::path path = dir_ / "plan" / "plan.mk";
  EXPECT_TRUE(dem::io::write_text_if_changed(path, "all: runs\n"));
  EXPECT_EQ(dem::io::read_text(path), "all: runs\n");
  // The same text again: the file (and the timestamp make compares) is untouched.
  const auto t0 = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(path, t0);
  EXPECT_FALSE(dem::io::write_text_if_changed(path, "all: runs\n"));
  EXPECT_EQ(fs::last_write_time(path), t0);
  EXPECT_TRUE(dem::io::write_text_if_changed(path, "all: runs figs\n"));
  EXPECT_NE(fs::last_write_time(path), t0);
  EXPECT_EQ(dem::io::read_text(path), "all: runs figs\n");
  EXPECT_FALSE(has_temp_files());
  EXPECT_THROW(dem::io::read_text(dir_ / "absent.json"), std::runtime_error);
}

TEST_F(IoTest, H5FileErrorsNameTheObject) {
  try {
    (void)dem::io::H5File::open_read(dir_ / "missing.h5");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5"), std::string::npos) << e.what();
  }
  const fs::path path = dir_ / "f.h5";
  {
    auto f = dem::io::H5File::create(path);
    f.write_doubles("/a/b/x", std::vector<double>{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, {2, 3});
    f.set_attribute("/a", "n", 3);
    EXPECT_THROW(f.write_doubles("/a/b/y", std::vector<double>{1.0}, {2}), std::runtime_error);
    f.close();
  }
  const auto f = dem::io::H5File::open_read(path);
  EXPECT_TRUE(f.exists("/a/b/x"));
  EXPECT_FALSE(f.exists("/a/b/x/z"));
  EXPECT_FALSE(f.exists("/nope/deeper"));
  EXPECT_EQ(f.read_doubles("/a/b/x").dims, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(f.read_attribute_int64("/a", "n"), 3);
  try {
    (void)f.read_doubles("/a/nope");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/a/nope"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)f.read_string("/a/b/x"), std::runtime_error);
}

// --- H5MD snapshots ---

// What frame t sets for grain `id`, so the file can be checked row by row.
Vec3 pos_of(std::uint32_t id, int t) { return {id + 0.25 * t, -1.0 * id, 0.5 * t + 0.125}; }
Vec3 vel_of(std::uint32_t id, int t) { return {1.0 * t, 1.0 * id, -1.0}; }
Vec3 ang_of(std::uint32_t id, int t) { return {0.5, 1.0 * t * id, -2.0 * id}; }

// Two frozen grains then three mobile, ids deliberately unsorted and not contiguous.
dem::ParticleStore small_store() {
  dem::ParticleStore p;
  p.add({0, 0, 0}, {}, 1.0, dem::Family::frozen_rotating, 7);
  p.add({0, 0, 0}, {}, 1.2, dem::Family::frozen_static, 2);
  p.add({0, 0, 0}, {}, 0.9, dem::Family::mobile, 5);
  p.add({0, 0, 0}, {}, 1.1, dem::Family::mobile, 0);
  p.add({0, 0, 0}, {}, 0.8, dem::Family::mobile, 9);
  return p;
}
const std::vector<std::uint32_t> kSortedIds{0, 2, 5, 7, 9};

void set_frame(dem::ParticleStore& p, int t) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = pos_of(p.id[i], t);
    p.v[i] = vel_of(p.id[i], t);
    p.w[i] = ang_of(p.id[i], t);
  }
}

TEST_F(IoTest, H5mdSnapshotsFollowIdOrderWithLinkedSteps) {
  const fs::path path = dir_ / "snap.h5";
  auto p = small_store();
  constexpr int kFrames = 3;
  {
    dem::io::H5mdSnapshotWriter w(path, p, "Test Author", "v0.1-test");
    for (int t = 0; t < kFrames; ++t) {
      p.permute({1, 0, 4, 2, 3});  // as spatial sorting would: frozen range stays in front
      set_frame(p, t);
      w.append(p, 1000L * t, 0.1 * t);
    }
    EXPECT_EQ(w.frames(), kFrames);
    EXPECT_FALSE(fs::exists(path));  // only the temp file until close
    EXPECT_TRUE(has_temp_files());
    w.close();
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(has_temp_files());

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Raw file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(file.id, 0);
  {
    Raw a{H5Aopen_by_name(file.id, "/h5md", "version", H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    Raw space{H5Aget_space(a.id), H5Sclose};
    ASSERT_EQ(H5Sget_simple_extent_npoints(space.id), 2);
    int version[2] = {0, 0};
    ASSERT_GE(H5Aread(a.id, H5T_NATIVE_INT, version), 0);
    EXPECT_EQ(version[0], 1);
    EXPECT_EQ(version[1], 1);
  }
  EXPECT_EQ(raw_attr_string(file.id, "/h5md/author", "name"), "Test Author");
  EXPECT_EQ(raw_attr_string(file.id, "/h5md/creator", "name"), "shear3d");
  EXPECT_EQ(raw_attr_string(file.id, "/h5md/creator", "version"), "v0.1-test");
  EXPECT_EQ(raw_attr<long long>(file.id, "/particles/all/box", "dimension", H5T_NATIVE_LLONG), 3);
  {
    Raw a{H5Aopen_by_name(file.id, "/particles/all/box", "boundary", H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    Raw type{H5Aget_type(a.id), H5Tclose};
    Raw space{H5Aget_space(a.id), H5Sclose};
    ASSERT_EQ(H5Sget_simple_extent_npoints(space.id), 3);
    const std::size_t width = H5Tget_size(type.id);
    std::string buf(3 * width, '\0');
    ASSERT_GE(H5Aread(a.id, type.id, buf.data()), 0);
    for (int k = 0; k < 3; ++k) EXPECT_STREQ(buf.c_str() + k * width, "none");
  }

  const std::size_t n = kSortedIds.size();
  const char* values[3] = {"/particles/all/position/value", "/particles/all/velocity/value",
                           "/particles/all/angular_velocity/value"};
  Vec3 (*expected[3])(std::uint32_t, int) = {pos_of, vel_of, ang_of};
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ(raw_dims(file.id, values[e]), (std::vector<hsize_t>{kFrames, n, 3}));
    const auto v = raw_doubles(file.id, values[e]);
    for (int t = 0; t < kFrames; ++t)
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3 x = expected[e](kSortedIds[k], t);
        const std::size_t at = (t * n + k) * 3;
        EXPECT_EQ(v[at], x.x) << values[e] << " frame " << t << " id " << kSortedIds[k];
        EXPECT_EQ(v[at + 1], x.y) << values[e] << " frame " << t << " id " << kSortedIds[k];
        EXPECT_EQ(v[at + 2], x.z) << values[e] << " frame " << t << " id " << kSortedIds[k];
      }
  }
  EXPECT_EQ(raw_ints(file.id, "/particles/all/id"), (std::vector<long long>{0, 2, 5, 7, 9}));
  EXPECT_EQ(raw_ints(file.id, "/particles/all/species"), (std::vector<long long>{0, 2, 0, 1, 0}));
  EXPECT_EQ(raw_doubles(file.id, "/particles/all/radius"), (std::vector<double>{0.55, 0.6, 0.45, 0.5, 0.4}));
  EXPECT_EQ(raw_ints(file.id, "/particles/all/position/step"), (std::vector<long long>{0, 1000, 2000}));
  EXPECT_EQ(raw_doubles(file.id, "/particles/all/position/time"), (std::vector<double>{0.0, 0.1, 0.2}));

  // step and time of velocity and angular_velocity are the very objects of position (hard links).
  for (const char* leaf : {"step", "time"}) {
    const std::string pos = std::string("/particles/all/position/") + leaf;
    const H5O_info_t base = raw_object_info(file.id, pos.c_str());
    EXPECT_EQ(base.rc, 3u) << pos;  // three links to one object
    for (const char* elem : {"velocity", "angular_velocity"}) {
      const std::string other = std::string("/particles/all/") + elem + "/" + leaf;
      const H5O_info_t info = raw_object_info(file.id, other.c_str());
      EXPECT_EQ(info.fileno, base.fileno) << other;
      EXPECT_EQ(info.addr, base.addr) << other;
    }
  }

  // value is chunked, extendible, and shuffled + deflated.
  {
    Raw ds{H5Dopen2(file.id, values[0], H5P_DEFAULT), H5Dclose};
    Raw dcpl{H5Dget_create_plist(ds.id), H5Pclose};
    EXPECT_EQ(H5Pget_layout(dcpl.id), H5D_CHUNKED);
    std::vector<H5Z_filter_t> filters;
    for (int k = 0; k < H5Pget_nfilters(dcpl.id); ++k) {
      unsigned flags = 0;
      std::size_t nelem = 0;
      unsigned cd[8];
      unsigned config = 0;
      filters.push_back(H5Pget_filter2(dcpl.id, static_cast<unsigned>(k), &flags, &nelem, cd, 0, nullptr, &config));
    }
    EXPECT_EQ(filters, (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE}));
    Raw space{H5Dget_space(ds.id), H5Sclose};
    hsize_t maxdims[3];
    H5Sget_simple_extent_dims(space.id, nullptr, maxdims);
    EXPECT_EQ(maxdims[0], H5S_UNLIMITED);
  }

  const fs::path xdmf = dem::io::H5mdSnapshotWriter::xdmf_path(path);
  EXPECT_EQ(xdmf.filename().string(), "snap.h5.xdmf");
  ASSERT_TRUE(fs::exists(xdmf));
  const std::string text = slurp(xdmf);
  EXPECT_NE(text.find("HyperSlab"), std::string::npos);
  EXPECT_NE(text.find("Dimensions=\"3 5 3\""), std::string::npos);  // T N 3 with T = 3 frames
  EXPECT_EQ(occurrences(text, "<Time "), 3u);
  EXPECT_NE(text.find("3 frames"), std::string::npos);
  EXPECT_NE(text.find("snap.h5:/particles/all/position/value"), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Polyvertex\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"angular_velocity\""), std::string::npos);
  EXPECT_NE(text.find("snap.h5:/particles/all/species"), std::string::npos);
}

TEST_F(IoTest, H5mdWriterClosesFromDestructorAndDiscardsOnException) {
  const fs::path kept = dir_ / "kept.h5";
  auto p = small_store();
  {
    dem::io::H5mdSnapshotWriter w(kept, p, "a", "v");
    set_frame(p, 0);
    w.append(p, 0, 0.0);
  }  // destructor closes
  EXPECT_TRUE(fs::exists(kept));
  EXPECT_TRUE(fs::exists(dem::io::H5mdSnapshotWriter::xdmf_path(kept)));

  const fs::path lost = dir_ / "lost.h5";
  try {
    dem::io::H5mdSnapshotWriter w(lost, p, "a", "v");
    w.append(p, 0, 0.0);
    throw std::runtime_error("the run blew up");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(lost));
  EXPECT_FALSE(fs::exists(dem::io::H5mdSnapshotWriter::xdmf_path(lost)));
  EXPECT_FALSE(has_temp_files());
}

TEST_F(IoTest, H5mdWriterRejectsAChangedGrainSet) {
  auto p = small_store();
  dem::io::H5mdSnapshotWriter w(dir_ / "s.h5", p, "a", "v");
  auto fewer = p;
  fewer.remove_if_not({true, true, true, true, false});
  EXPECT_THROW(w.append(fewer, 0, 0.0), std::runtime_error);
  auto other = small_store();
  other.id[4] = 42;
  EXPECT_THROW(w.append(other, 0, 0.0), std::runtime_error);
  w.append(p, 0, 0.0);
  w.close();
  EXPECT_EQ(w.frames(), 1);
}

}  // namespace
