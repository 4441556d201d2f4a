#include <stdexcept>

#include "io/h5_file.hpp"
#include "io/observables_file.hpp"
#include "io/packing_attributes.hpp"
#include "io/run_file_data.hpp"

namespace dem::io {

namespace {

constexpr const char* kFormat = kRunFormat;
constexpr std::int64_t kFormatVersion = kRunFormatVersion;

// A 1-D dataset of the expected length (n == 0: any length).
std::vector<double> read_vector(const H5File& f, const std::string& path, std::size_t n = 0) {
  auto a = f.read_doubles(path);
  if (a.dims.size() != 1 || (n != 0 && a.dims[0] != n))
    throw std::runtime_error("read_run_file: " + path + " has an unexpected shape in " + f.path().string());
  return std::move(a.values);
}

std::vector<double> read_grid(const H5File& f, const std::string& path, std::size_t nh, std::size_t nr) {
  auto a = f.read_doubles(path);
  if (a.dims != std::vector<std::size_t>{nh, nr})
    throw std::runtime_error("read_run_file: " + path + " is not [n_h][n_r] in " + f.path().string());
  return std::move(a.values);
}

// Opens `path`, refusing a file that is not a run file (`who` names the caller in the error).
H5File open_run_file(const std::filesystem::path& path, const char* who) {
  H5File f = H5File::open_read(path);
  if (!f.has_attribute("/", "format") || f.read_attribute_string("/", "format") != kFormat)
    throw std::runtime_error(std::string(who) + ": " + path.string() + " is not a " + kFormat + " file");
  return f;
}
}  // namespace

double read_run_speed(const std::filesystem::path& path) {
  return open_run_file(path, "read_run_speed").read_attribute_double("/", "particle_steps_per_s");
}

RunFileData read_run_file(const std::filesystem::path& path) {
  const H5File f = open_run_file(path, "read_run_file");
  RunFileData d;
  d.format_version = f.read_attribute_int64("/", "format_version");
  if (d.format_version < kFormatVersion)
    throw std::runtime_error("read_run_file: " + path.string() + " has format_version " +
                             std::to_string(d.format_version) + ": written by an older shear3d, re-run it (format " +
                             std::to_string(kFormatVersion) + " adds the height profiles and the measured free surface)");
  if (d.format_version != kFormatVersion)
    throw std::runtime_error("read_run_file: " + path.string() + " has format_version " +
                             std::to_string(d.format_version) + ", this build reads " + std::to_string(kFormatVersion) +
                             " (written by a newer shear3d?)");
  d.code_revision = f.read_attribute_string("/", "code_revision");
  d.seed = f.read_attribute_uint64("/", "seed");
  d.run_id = f.read_attribute_string("/", "run_id");
  d.initial = f.has_attribute("/", "initial") ? f.read_attribute_string("/", "initial") : "";
  d.wall_s = f.read_attribute_double("/", "wall_s");
  d.cpu_s = f.has_attribute("/", "cpu_s") ? f.read_attribute_double("/", "cpu_s") : NAN;
  d.particle_steps_per_s = f.read_attribute_double("/", "particle_steps_per_s");
  d.resumed_from_step = f.read_attribute_int64("/", "resumed_from_step");
  d.processes = f.has_attribute("/", "processes") ? f.read_attribute_int64("/", "processes") : 1;
  if (f.has_attribute("/target", "observable")) {
    d.target.observable = f.read_attribute_string("/target", "observable");
    d.target.target = f.read_attribute_double("/target", "target");
    d.target.reached = f.read_attribute_double("/target", "reached");
    d.target.met = f.read_attribute_int64("/target", "met") != 0;
    d.target.averaged_time = f.read_attribute_double("/target", "averaged_time");
    d.target.extra_wall_s = f.read_attribute_double("/target", "extra_wall_s");
  }
  if (f.has_attribute("/settle", "wall_s")) d.settle_wall_s = f.read_attribute_double("/settle", "wall_s");
  if (f.has_attribute("/settle", "cpu_s")) d.settle_cpu_s = f.read_attribute_double("/settle", "cpu_s");
  d.config_json = f.read_string("/parameters/config");
  d.spec_text = f.read_string("/parameters/spec");

  d.r_edges = read_vector(f, "/bins/r_edges");
  d.h_edges = read_vector(f, "/bins/h_edges");
  if (d.r_edges.size() < 2 || d.h_edges.size() < 2)
    throw std::runtime_error("read_run_file: " + path.string() + " has no bins");
  d.n_r = d.r_edges.size() - 1;
  d.n_h = d.h_edges.size() - 1;
  d.omega = read_grid(f, "/field/omega", d.n_h, d.n_r);
  d.omega_err = read_grid(f, "/field/omega_err", d.n_h, d.n_r);
  d.omega_err_fixed = read_grid(f, "/field/omega_err_fixed", d.n_h, d.n_r);
  d.omega_tau_int = read_grid(f, "/field/omega_tau_int", d.n_h, d.n_r);
  d.omega_plateau = read_grid(f, "/field/omega_plateau", d.n_h, d.n_r);
  d.count = read_grid(f, "/field/count", d.n_h, d.n_r);
  d.packing_fraction = read_grid(f, "/field/packing_fraction", d.n_h, d.n_r);

  const auto read_profile = [&](const std::string& g, const char* centres_name, std::size_t n) {
    RunProfile p;
    p.centers = read_vector(f, g + "/" + centres_name, n);
    p.omega = read_vector(f, g + "/omega", n);
    p.omega_err = read_vector(f, g + "/omega_err", n);
    p.omega_err_fixed = read_vector(f, g + "/omega_err_fixed", n);
    p.tau_int = read_vector(f, g + "/tau_int", n);
    p.plateau = read_vector(f, g + "/plateau", n);
    p.count = read_vector(f, g + "/count", n);
    return p;
  };
  d.surface = read_profile("/profiles/surface", "r_centers", d.n_r);
  d.axial = read_profile("/profiles/axial", "h_centers", d.n_h);
  d.surface_depth = f.read_attribute_double("/profiles/surface", "surface_depth");
  d.axis_radius = f.read_attribute_double("/profiles/axial", "axis_radius");

  d.heights.free_surface_height = f.read_attribute_double("/profiles/height", "free_surface_height");
  d.heights.bulk_fraction = f.read_attribute_double("/profiles/height", "bulk_fraction");
  d.heights.phi_edges = read_vector(f, "/profiles/height/phi_edges");
  d.heights.phi = read_vector(f, "/profiles/height/phi", d.heights.phi_edges.size() - 1);
  d.heights.density_edges = read_vector(f, "/profiles/height/density_edges");
  d.heights.density = read_vector(f, "/profiles/height/density", d.heights.density_edges.size() - 1);
  d.packing = read_packing_attributes(f, "/packing");

  d.drive_torque = f.read_attribute_double("/drive", "torque");
  d.drive_torque_err = f.read_attribute_double("/drive", "torque_err");
  d.drive_torque_err_fixed = f.read_attribute_double("/drive", "torque_err_fixed");
  d.drive_torque_tau_int = f.read_attribute_double("/drive", "torque_tau_int");
  d.drive_torque_plateau = f.read_attribute_double("/drive", "torque_plateau");
  d.samples = static_cast<long>(f.read_attribute_int64("/measurement", "samples"));
  d.blocks = static_cast<long>(f.read_attribute_int64("/measurement", "blocks"));
  d.sample_interval = f.read_attribute_double("/measurement", "sample_interval");
  if (has_observables(f)) d.observables = read_observables(f);
  return d;
}

}  // namespace dem::io
