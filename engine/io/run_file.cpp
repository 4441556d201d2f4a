#include "io/run_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "io/atomic_file.hpp"
#include "io/packing_attributes.hpp"
#include "io/h5_file.hpp"
#include "io/h5md_root.hpp"
#include "io/observables_file.hpp"

namespace dem::io {

namespace {

using scene::CellConfig;

constexpr const char* kFormat = kRunFormat;
constexpr std::int64_t kFormatVersion = kRunFormatVersion;

// Every CellConfig field, once: f(section, name, value) with section "" (top level), "contact" or
// "guard". Both the JSON and the /parameters attributes come from this list.
template <class F>
void visit_config(const CellConfig& c, F&& f) {
  f("", "split_radius", c.split_radius);
  f("", "outer_radius", c.outer_radius);
  f("", "fill_height", c.fill_height);
  f("", "bottom_diameter", c.bottom_diameter);
  f("", "bottom", c.bottom);
  f("", "floor", c.floor);
  f("", "diameter", c.diameter);
  f("", "polydispersity", c.polydispersity);
  f("contact", "normal_law", c.contact.normal_law);
  f("contact", "k_n", c.contact.k_n);
  f("contact", "k_t", c.contact.k_t);
  f("contact", "gamma_n", c.contact.gamma_n);
  f("contact", "gamma_t", c.contact.gamma_t);
  f("contact", "mu", c.contact.mu);
  f("contact", "mu_wall", c.contact.mu_wall);
  f("contact", "tangential", c.contact.tangential);
  f("contact", "precision", c.contact.precision);
  f("", "omega", c.omega);
  f("", "gravity", c.gravity);
  f("", "dt", c.dt);
  f("", "skin", c.skin);
  f("", "sort_every_rebuilds", c.sort_every_rebuilds);
  f("guard", "max_overlap_ratio", c.guard.max_overlap_ratio);
  f("guard", "max_speed", c.guard.max_speed);
  f("guard", "escape_margin", c.guard.escape_margin);
  f("", "settle_ke_threshold", c.settle_ke_threshold);
  f("", "settle_max_time", c.settle_max_time);
  f("", "settle_check_interval", c.settle_check_interval);
  f("", "transient_time", c.transient_time);
  f("", "average_time", c.average_time);
  f("", "sample_interval", c.sample_interval);
  f("", "blocks", c.blocks);
  f("", "checkpoint_interval", c.checkpoint_interval);
  f("", "target_observable", c.target_observable);
  f("", "target_error", c.target_error);
  f("", "max_average_time", c.max_average_time);
  f("", "bin_dr", c.bin_dr);
  f("", "bin_dh", c.bin_dh);
  f("", "surface_depth", c.surface_depth);
  f("", "axis_radius", c.axis_radius);
  f("", "snapshot_interval", c.snapshot_interval);
  f("", "energy_budget", c.energy_budget);
  f("", "observables_interval", c.observables_interval);
  f("", "seed", c.seed);
}
// A new CellConfig field changes its size: add it to visit_config, then update this number.
static_assert(sizeof(CellConfig) == 480, "CellConfig changed: record the new field in visit_config");

std::string config_json(const CellConfig& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  visit_config(c, [&](const std::string& section, const char* name, const auto& value) {
    if (section.empty())
      j[name] = value;
    else
      j[section][name] = value;
  });
  return j.dump(2);
}

void write_config_attributes(H5File& f, const std::string& group, const CellConfig& c) {
  visit_config(c, [&](const std::string& section, const char* name, const auto& value) {
    const std::string attr = section == "guard" ? "guard_" + std::string(name) : std::string(name);
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, bool>)
      f.set_attribute(group, attr, std::int64_t{value ? 1 : 0});
    else
      f.set_attribute(group, attr, value);
  });
}

std::vector<double> centres(const std::vector<double>& edges) {
  std::vector<double> c;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k) c.push_back(0.5 * (edges[k] + edges[k + 1]));
  return c;
}

void require_size(const std::vector<double>& v, std::size_t n, const char* name) {
  if (v.size() != n)
    throw std::runtime_error(std::string("write_run_file: ") + name + " has " + std::to_string(v.size()) +
                             " values, the bins need " + std::to_string(n));
}

void validate(const measure::OmegaResult& o) {
  if (o.r_edges.size() < 2 || o.h_edges.size() < 2)
    throw std::runtime_error("write_run_file: the result needs at least one radial and one height bin");
  const std::size_t nr = o.r_edges.size() - 1, nh = o.h_edges.size() - 1;
  require_size(o.omega, nr * nh, "omega");
  require_size(o.omega_err, nr * nh, "omega_err");
  require_size(o.omega_err_fixed, nr * nh, "omega_err_fixed");
  require_size(o.omega_tau_int, nr * nh, "omega_tau_int");
  require_size(o.omega_plateau, nr * nh, "omega_plateau");
  require_size(o.count, nr * nh, "count");
  require_size(o.packing_fraction, nr * nh, "packing_fraction");
  for (const auto* v : {&o.surface_omega, &o.surface_err, &o.surface_err_fixed, &o.surface_tau_int, &o.surface_plateau,
                        &o.surface_count})
    require_size(*v, nr, "surface profile");
  if (o.heights.phi.size() + 1 != o.heights.phi_edges.size() || o.heights.density.size() + 1 != o.heights.density_edges.size())
    throw std::runtime_error("write_run_file: the height profiles need one more edge than values");
  for (const auto* v : {&o.axial_omega, &o.axial_err, &o.axial_err_fixed, &o.axial_tau_int, &o.axial_plateau, &o.axial_count})
    require_size(*v, nh, "axial profile");
}

void write_with_unit(H5File& f, const std::string& path, const std::vector<double>& v,
                     const std::vector<std::size_t>& dims, const char* unit) {
  f.write_doubles(path, v, dims);
  f.set_attribute(path, "unit", unit);
}

// Stage names become group names: HDF5 reserves '/', and "." names the current group.
std::string stage_group(const std::string& name, std::size_t index) {
  std::string s = name;
  for (char& ch : s)
    if (ch == '/') ch = '_';
  if (s.empty() || s == "." || s == "..") s = "stage" + std::to_string(index);
  return "/timing/" + s;
}

void write_contents(H5File& f, const scene::CellRunResult& r, const RunMetadata& meta) {
  const auto& o = r.omega;
  const std::size_t nr = o.r_edges.size() - 1, nh = o.h_edges.size() - 1;

  f.set_attribute("/", "format", kFormat);
  f.set_attribute("/", "format_version", kFormatVersion);
  f.set_attribute("/", "code_revision", meta.code_revision);
  f.set_attribute("/", "seed", meta.seed);
  f.set_attribute("/", "started_utc", meta.started_utc);
  f.set_attribute("/", "finished_utc", meta.finished_utc);
  f.set_attribute("/", "wall_s", r.wall_s);
  f.set_attribute("/", "cpu_s", r.cpu_s);
  f.set_attribute("/", "processes", static_cast<std::int64_t>(meta.processes));
  f.set_attribute("/", "particle_steps_per_s", r.particle_steps_per_s);
  f.set_attribute("/", "effects", r.effects);
  f.set_attribute("/", "command_line", meta.command_line);
  f.set_attribute("/", "neighbor_builds", static_cast<std::int64_t>(r.neighbor_builds));
  f.set_attribute("/", "run_id", meta.run_id);
  f.set_attribute("/", "initial", meta.initial);
  // -1, or the step of the checkpoint this process resumed (timings then cover only the resumed part).
  f.set_attribute("/", "resumed_from_step", static_cast<std::int64_t>(r.resumed_from_step));

  f.create_group("/parameters");
  write_config_attributes(f, "/parameters", r.config);
  f.write_string("/parameters/spec", meta.spec_text);
  f.set_attribute("/parameters/spec", "path", meta.spec_path);
  f.write_string("/parameters/config", config_json(r.config));

  write_with_unit(f, "/bins/r_edges", o.r_edges, {o.r_edges.size()}, "d");
  write_with_unit(f, "/bins/h_edges", o.h_edges, {o.h_edges.size()}, "d");

  const std::vector<std::size_t> grid{nh, nr};
  write_with_unit(f, "/field/omega", o.omega, grid, "sqrt(g/d)");
  write_with_unit(f, "/field/omega_err", o.omega_err, grid, "sqrt(g/d)");
  write_with_unit(f, "/field/omega_err_fixed", o.omega_err_fixed, grid, "sqrt(g/d)");
  write_with_unit(f, "/field/omega_tau_int", o.omega_tau_int, grid, "tau");
  write_with_unit(f, "/field/omega_plateau", o.omega_plateau, grid, "1");
  write_with_unit(f, "/field/count", o.count, grid, "grains per sample");
  write_with_unit(f, "/field/packing_fraction", o.packing_fraction, grid, "1");

  f.create_group("/profiles/surface");
  f.set_attribute("/profiles/surface", "surface_height", o.surface_height);
  f.set_attribute("/profiles/surface", "surface_depth", r.config.surface_depth);
  write_with_unit(f, "/profiles/surface/r_centers", centres(o.r_edges), {nr}, "d");
  write_with_unit(f, "/profiles/surface/omega", o.surface_omega, {nr}, "sqrt(g/d)");
  write_with_unit(f, "/profiles/surface/omega_err", o.surface_err, {nr}, "sqrt(g/d)");
  write_with_unit(f, "/profiles/surface/omega_err_fixed", o.surface_err_fixed, {nr}, "sqrt(g/d)");
  write_with_unit(f, "/profiles/surface/tau_int", o.surface_tau_int, {nr}, "tau");
  write_with_unit(f, "/profiles/surface/plateau", o.surface_plateau, {nr}, "1");
  write_with_unit(f, "/profiles/surface/count", o.surface_count, {nr}, "grains per sample");

  f.create_group("/profiles/axial");
  f.set_attribute("/profiles/axial", "axis_radius", r.config.axis_radius);
  write_with_unit(f, "/profiles/axial/h_centers", centres(o.h_edges), {nh}, "d");
  write_with_unit(f, "/profiles/axial/omega", o.axial_omega, {nh}, "sqrt(g/d)");
  write_with_unit(f, "/profiles/axial/omega_err", o.axial_err, {nh}, "sqrt(g/d)");
  write_with_unit(f, "/profiles/axial/omega_err_fixed", o.axial_err_fixed, {nh}, "sqrt(g/d)");
  write_with_unit(f, "/profiles/axial/tau_int", o.axial_tau_int, {nh}, "tau");
  write_with_unit(f, "/profiles/axial/plateau", o.axial_plateau, {nh}, "1");
  write_with_unit(f, "/profiles/axial/count", o.axial_count, {nh}, "grains per sample");

  f.create_group("/profiles/height");
  f.set_attribute("/profiles/height", "free_surface_height", o.heights.free_surface_height);
  f.set_attribute("/profiles/height", "bulk_fraction", o.heights.bulk_fraction);
  write_with_unit(f, "/profiles/height/phi_edges", o.heights.phi_edges, {o.heights.phi_edges.size()}, "d");
  write_with_unit(f, "/profiles/height/phi", o.heights.phi, {o.heights.phi.size()}, "1");
  write_with_unit(f, "/profiles/height/density_edges", o.heights.density_edges, {o.heights.density_edges.size()}, "d");
  write_with_unit(f, "/profiles/height/density", o.heights.density, {o.heights.density.size()}, "1/d^3");

  f.create_group("/packing");
  write_packing_attributes(f, "/packing", r.packing);

  if (!r.target.observable.empty()) {
    f.create_group("/target");
    f.set_attribute("/target", "observable", r.target.observable);
    f.set_attribute("/target", "target", r.target.target);
    f.set_attribute("/target", "reached", r.target.reached);
    f.set_attribute("/target", "met", std::int64_t{r.target.met ? 1 : 0});
    f.set_attribute("/target", "averaged_time", r.target.averaged_time);
    f.set_attribute("/target", "extra_wall_s", r.target.extra_wall_s);
  }
  if (r.energy) {
    const EnergyBudget& e = *r.energy;
    f.create_group("/energy");
    f.set_attribute("/energy", "unit", std::string("m g d"));
    f.set_attribute("/energy", "steps", static_cast<std::int64_t>(e.steps));
    for (const auto& [name, value] :
         {std::pair{"drive_work", e.drive_work}, {"damping", e.damping}, {"sliding", e.sliding}, {"stiffness", e.stiffness},
          {"kinetic_change", e.now.kinetic_translational + e.now.kinetic_rotational - e.start.kinetic_translational -
                                 e.start.kinetic_rotational},
          {"gravity_change", e.now.gravity - e.start.gravity},
          {"elastic_change", e.now.elastic_normal + e.now.elastic_tangential - e.start.elastic_normal -
                                 e.start.elastic_tangential},
          {"kinetic_end", e.now.kinetic_translational + e.now.kinetic_rotational},
          {"elastic_end", e.now.elastic_normal + e.now.elastic_tangential}, {"residual", e.residual()}})
      f.set_attribute("/energy", name, value);
  }
  f.create_group("/settle");
  f.set_attribute("/settle", "time", r.settle.time);
  f.set_attribute("/settle", "ke_per_grain", r.settle.ke_per_grain);
  if (std::isfinite(r.settle.wall_s)) f.set_attribute("/settle", "wall_s", r.settle.wall_s);
  if (std::isfinite(r.settle.cpu_s)) f.set_attribute("/settle", "cpu_s", r.settle.cpu_s);

  f.create_group("/drive");
  f.set_attribute("/drive", "torque", o.drive_torque);
  f.set_attribute("/drive", "torque_err", o.drive_torque_err);
  f.set_attribute("/drive", "torque_err_fixed", o.drive_torque_err_fixed);
  f.set_attribute("/drive", "torque_tau_int", o.drive_torque_tau_int);
  f.set_attribute("/drive", "torque_plateau", o.drive_torque_plateau);

  if (r.observables.every > 0) {  // H5MD's /observables, so H5MD tools read the series
    write_h5md_root(f, "shear3d", meta.code_revision);
    write_observables(f, r.observables);
  }

  f.create_group("/measurement");
  f.set_attribute("/measurement", "samples", static_cast<std::int64_t>(o.samples));
  f.set_attribute("/measurement", "blocks", static_cast<std::int64_t>(o.blocks));
  f.set_attribute("/measurement", "sample_interval", o.sample_interval);

  f.create_group("/timing");
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    const auto& s = r.stages[k];
    const std::string g = stage_group(s.name, k);
    if (f.exists(g)) throw std::runtime_error("write_run_file: two timing stages named '" + s.name + "'");
    f.create_group(g);
    f.set_attribute(g, "index", static_cast<std::int64_t>(k));
    f.set_attribute(g, "steps", static_cast<std::int64_t>(s.steps));
    f.set_attribute(g, "wall_s", s.wall_s);
    f.set_attribute(g, "particle_steps_per_s", s.particle_steps_per_s);
  }
}

}  // namespace

void write_run_file(const std::filesystem::path& path, const scene::CellRunResult& result, const RunMetadata& meta) {
  validate(result.omega);
  AtomicPath out(path);
  H5File f = H5File::create(out.temp());
  write_contents(f, result, meta);
  f.close();
  out.commit();
}

}  // namespace dem::io
