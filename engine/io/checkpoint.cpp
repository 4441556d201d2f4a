#include "io/checkpoint.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>
#include <stdexcept>
#include <unordered_set>

#include "core/error.hpp"
#include "core/revision.hpp"
#include "io/atomic_file.hpp"
#include "io/packing_attributes.hpp"
#include "io/h5_file.hpp"
#include "io/observables_file.hpp"
#include "walls/wall_set.hpp"

namespace dem::io {

namespace {

constexpr const char* kFormat = "shear3d-checkpoint";
constexpr std::int64_t kVersion = 1;

void put_vec3(H5File& f, const std::string& path, const std::vector<Vec3>& v) {
  if (v.empty()) return;
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  f.write_doubles(path, std::span<const double>(&v[0].x, 3 * v.size()), {v.size(), 3});
}
void put_doubles(H5File& f, const std::string& path, const std::vector<double>& v) {
  if (!v.empty()) f.write_doubles(path, v);
}
template <class T>
void put_ints(H5File& f, const std::string& path, const std::vector<T>& v) {
  if (v.empty()) return;
  std::vector<std::int64_t> w(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) w[i] = static_cast<std::int64_t>(v[i]);
  f.write_int64s(path, w);
}

// Step numbers (and counts of steps) are at most 2^53, as a spec's times are (spec/cell_consistency.cpp):
// a run continues from them without overflowing.
constexpr std::int64_t kMaxSteps = std::int64_t{1} << 53;

// Reading is checked: anything wrong in a file is an InputError naming the file and the dataset or
// attribute (the H5File errors name them too, and become InputErrors in as_input below).
[[noreturn]] void bad(const H5File& f, const std::string& what) { throw InputError(f.path().string() + ": " + what); }

// A dataset's extent, refused before it is read if it holds more values than the file has room for
// (a checkpoint is stored uncompressed: a larger extent is a damaged or forged header, not data).
std::vector<std::size_t> checked_dims(const H5File& f, const std::string& path) { return f.dims_within_file(path); }

std::vector<Vec3> get_vec3(const H5File& f, const std::string& path) {
  std::vector<Vec3> out;
  if (!f.exists(path)) return out;
  const auto dims = checked_dims(f, path);
  if (dims.size() != 2 || dims[1] != 3) bad(f, "dataset '" + path + "' is not [N][3]");
  const auto a = f.read_doubles(path);
  out.resize(a.dims[0]);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]};
  return out;
}
std::vector<double> get_doubles(const H5File& f, const std::string& path) {
  if (!f.exists(path)) return {};
  if (checked_dims(f, path).size() != 1) bad(f, "dataset '" + path + "' is not one-dimensional");
  return f.read_doubles(path).values;
}
std::vector<std::int64_t> get_int64s(const H5File& f, const std::string& path) {
  if (!f.exists(path)) return {};
  if (checked_dims(f, path).size() != 1) bad(f, "dataset '" + path + "' is not one-dimensional");
  return f.read_int64s(path).values;
}
// Integers in [lo, hi], as T.
template <class T>
std::vector<T> get_ints(const H5File& f, const std::string& path, std::int64_t lo, std::int64_t hi) {
  std::vector<T> out;
  const auto values = get_int64s(f, path);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (values[i] < lo || values[i] > hi)
      bad(f, "dataset '" + path + "': element " + std::to_string(i) + " is " + std::to_string(values[i]) + ", outside " +
                 std::to_string(lo) + ".." + std::to_string(hi));
    out.push_back(static_cast<T>(values[i]));
  }
  return out;
}
// A scalar integer attribute in [lo, hi].
std::int64_t get_count(const H5File& f, const std::string& object, const std::string& name, std::int64_t lo,
                       std::int64_t hi = INT64_MAX) {
  const std::int64_t v = f.read_attribute_int64(object, name);
  if (v < lo || v > hi)
    bad(f, "attribute '" + name + "' of '" + object + "' is " + std::to_string(v) + ", outside " + std::to_string(lo) + ".." +
               std::to_string(hi));
  return v;
}
double get_finite(const H5File& f, const std::string& object, const std::string& name) {
  const double v = f.read_attribute_double(object, name);
  if (!std::isfinite(v)) bad(f, "attribute '" + name + "' of '" + object + "' is not finite");
  return v;
}
void require_finite(const H5File& f, const std::string& path, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) bad(f, "dataset '" + path + "': element " + std::to_string(i) + " is not finite");
}
void require_finite(const H5File& f, const std::string& path, const std::vector<Vec3>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!is_finite(v[i])) bad(f, "dataset '" + path + "': row " + std::to_string(i) + " is not finite");
}

// The energy budget's numbers by name: /energy attributes (only if the run keeps a budget).
std::vector<std::pair<const char*, double*>> energy_fields(EnergyBudget& e) {
  return {{"drive_work", &e.drive_work}, {"damping", &e.damping}, {"sliding", &e.sliding}, {"stiffness", &e.stiffness},
          {"last_drive_power", &e.last_drive_power}, {"last_damping_power", &e.last_damping_power},
          {"start_kinetic_translational", &e.start.kinetic_translational},
          {"start_kinetic_rotational", &e.start.kinetic_rotational}, {"start_gravity", &e.start.gravity},
          {"start_elastic_normal", &e.start.elastic_normal}, {"start_elastic_tangential", &e.start.elastic_tangential},
          {"kinetic_translational", &e.now.kinetic_translational}, {"kinetic_rotational", &e.now.kinetic_rotational},
          {"gravity", &e.now.gravity}, {"elastic_normal", &e.now.elastic_normal},
          {"elastic_tangential", &e.now.elastic_tangential}};
}

void put_energy(H5File& f, EnergyBudget e) {
  f.create_group("/energy");
  f.set_attribute("/energy", "started", static_cast<std::int64_t>(e.started));
  f.set_attribute("/energy", "steps", static_cast<std::int64_t>(e.steps));
  for (const auto& [name, value] : energy_fields(e)) f.set_attribute("/energy", name, *value);
}

std::optional<EnergyBudget> get_energy(const H5File& f) {
  if (!f.exists("/energy")) return std::nullopt;
  EnergyBudget e;
  e.started = get_count(f, "/energy", "started", 0, 1) != 0;
  e.steps = get_count(f, "/energy", "steps", 0, kMaxSteps);
  for (const auto& [name, value] : energy_fields(e)) *value = get_finite(f, "/energy", name);
  return e;
}

void put_state(H5File& f, const SimulationState& s) {
    f.set_attribute("/", "step", static_cast<std::int64_t>(s.step));
    f.set_attribute("/", "drive_omega", s.drive.omega);
    f.set_attribute("/", "drive_start_step", static_cast<std::int64_t>(s.drive.start_step));
    f.set_attribute("/", "n_frozen", static_cast<std::int64_t>(s.particles.n_frozen));
    f.set_attribute("/", "rebuilds_since_sort", static_cast<std::int64_t>(s.rebuilds_since_sort));
    f.set_attribute("/", "neighbor_builds", static_cast<std::int64_t>(s.neighbors.builds));
    const ParticleStore& p = s.particles;
    f.create_group("/particles");
    f.set_attribute("/particles", "grains", static_cast<std::int64_t>(p.size()));
    f.set_attribute("/particles", "wall_slots", static_cast<std::int64_t>(p.wall_shear.size()));
    put_vec3(f, "/particles/x", p.x);
    put_vec3(f, "/particles/v", p.v);
    put_vec3(f, "/particles/w", p.w);
    put_vec3(f, "/particles/f", p.f);
    put_vec3(f, "/particles/t", p.t);
    put_vec3(f, "/particles/x_ref", p.x_ref);
    put_doubles(f, "/particles/radius", p.radius);
    put_doubles(f, "/particles/mass", p.mass);
    put_doubles(f, "/particles/inv_mass", p.inv_mass);
    put_doubles(f, "/particles/inv_inertia", p.inv_inertia);
    put_ints(f, "/particles/id", p.id);
    std::vector<std::int64_t> family(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) family[i] = static_cast<std::int64_t>(p.family[i]);
    put_ints(f, "/particles/family", family);
    for (std::size_t k = 0; k < p.wall_shear.size(); ++k)
      put_vec3(f, "/particles/wall_shear_" + std::to_string(k), p.wall_shear[k]);
    f.create_group("/neighbors");
    f.set_attribute("/neighbors", "pairs", static_cast<std::int64_t>(s.neighbors.first.size()));
    put_ints(f, "/neighbors/first", s.neighbors.first);
    put_ints(f, "/neighbors/second", s.neighbors.second);
    put_vec3(f, "/neighbors/shear", s.neighbors.shear);
    put_vec3(f, "/neighbors/x_at_build", s.neighbors.x_at_build);
    if (s.energy) put_energy(f, *s.energy);
}

H5File create_file(const std::filesystem::path& temp, const std::string& kind, const std::string& label) {
  H5File f = H5File::create(temp);
  f.set_attribute("/", "format", kFormat);
  f.set_attribute("/", "format_version", kVersion);
  f.set_attribute("/", "kind", kind);
  f.set_attribute("/", "code_revision", code_revision());
  f.set_attribute("/", "label", label);
  return f;
}

H5File open_file(const std::filesystem::path& path, const std::string& kind, std::string* label) {
  H5File f = H5File::open_read(path);
  if (!f.has_attribute("/", "format") || f.read_attribute_string("/", "format") != kFormat)
    bad(f, "not a shear3d checkpoint (no attribute 'format' = \"" + std::string(kFormat) + "\" on '/')");
  if (f.read_attribute_int64("/", "format_version") != kVersion) bad(f, "unsupported checkpoint version (attribute 'format_version' of '/')");
  if (f.read_attribute_string("/", "kind") != kind)
    bad(f, "a '" + f.read_attribute_string("/", "kind") + "' checkpoint, not '" + kind + "' (attribute 'kind' of '/')");
  if (label) *label = f.read_attribute_string("/", "label");
  return f;
}

// The state as Simulation(state, params) expects it (sim/simulation.hpp, particle_store.hpp,
// neighbor_list.hpp): columns of one length, frozen grains first, finite values, positive radii and
// masses, inverse masses 0 for frozen grains, a pair list of these grains sorted by its first grain,
// contact histories for all pairs and walls or for none.
SimulationState get_state(const H5File& f) {
  SimulationState s;
  s.step = get_count(f, "/", "step", 0, kMaxSteps);
  s.drive.omega = get_finite(f, "/", "drive_omega");
  s.drive.start_step = get_count(f, "/", "drive_start_step", -1, s.step);
  s.rebuilds_since_sort = get_count(f, "/", "rebuilds_since_sort", 0, kMaxSteps);
  // Every grain takes well over 8 bytes of the file: a larger count is damage (and no allocation is made for it).
  std::error_code ec;
  const auto file_bytes = static_cast<std::int64_t>(std::filesystem::file_size(f.path(), ec));
  const auto n = static_cast<std::size_t>(get_count(f, "/particles", "grains", 0, ec ? INT64_MAX : file_bytes / 8));
  ParticleStore& p = s.particles;
  p.x = get_vec3(f, "/particles/x");
  p.v = get_vec3(f, "/particles/v");
  p.w = get_vec3(f, "/particles/w");
  p.f = get_vec3(f, "/particles/f");
  p.t = get_vec3(f, "/particles/t");
  p.x_ref = get_vec3(f, "/particles/x_ref");
  p.radius = get_doubles(f, "/particles/radius");
  p.mass = get_doubles(f, "/particles/mass");
  p.inv_mass = get_doubles(f, "/particles/inv_mass");
  p.inv_inertia = get_doubles(f, "/particles/inv_inertia");
  p.id = get_ints<std::uint32_t>(f, "/particles/id", 0, UINT32_MAX);
  for (const auto fam : get_ints<std::uint8_t>(f, "/particles/family", 0, static_cast<std::int64_t>(Family::frozen_static)))
    p.family.push_back(static_cast<Family>(fam));
  const std::pair<const char*, std::size_t> columns[] = {
      {"x", p.x.size()}, {"v", p.v.size()}, {"w", p.w.size()}, {"f", p.f.size()}, {"t", p.t.size()},
      {"x_ref", p.x_ref.size()}, {"radius", p.radius.size()}, {"mass", p.mass.size()}, {"inv_mass", p.inv_mass.size()},
      {"inv_inertia", p.inv_inertia.size()}, {"id", p.id.size()}, {"family", p.family.size()}};
  for (const auto& [name, size] : columns)
    if (size != n)
      bad(f, "dataset '/particles/" + std::string(name) + "' has " + std::to_string(size) + " rows, but attribute 'grains' of '/particles' says " +
                 std::to_string(n) + (size == 0 ? " (missing?)" : ""));
  p.n_frozen = static_cast<std::size_t>(get_count(f, "/", "n_frozen", 0, static_cast<std::int64_t>(n)));
  for (const auto& [name, v] : {std::pair<const char*, const std::vector<Vec3>*>{"x", &p.x}, {"v", &p.v}, {"w", &p.w}, {"f", &p.f},
                                {"t", &p.t}, {"x_ref", &p.x_ref}})
    require_finite(f, std::string("/particles/") + name, *v);
  std::unordered_set<std::uint32_t> ids;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string grain = "grain " + std::to_string(i);
    if (is_frozen(p.family[i]) != (i < p.n_frozen))
      bad(f, "dataset '/particles/family': " + grain + " is " + (is_frozen(p.family[i]) ? "frozen" : "mobile") +
                 ", but attribute 'n_frozen' of '/' puts the frozen grains at 0.." + std::to_string(p.n_frozen) + " (frozen first)");
    if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0.0)) bad(f, "dataset '/particles/radius': " + grain + " is not finite and > 0");
    if (!(std::isfinite(p.mass[i]) && p.mass[i] > 0.0)) bad(f, "dataset '/particles/mass': " + grain + " is not finite and > 0");
    const bool frozen = is_frozen(p.family[i]);
    for (const auto& [name, v] : {std::pair<const char*, double>{"inv_mass", p.inv_mass[i]}, {"inv_inertia", p.inv_inertia[i]}})
      if (frozen ? v != 0.0 : !(std::isfinite(v) && v > 0.0))
        bad(f, "dataset '/particles/" + std::string(name) + "': " + grain + (frozen ? " is frozen: must be 0" : " is not finite and > 0"));
    if (!ids.insert(p.id[i]).second) bad(f, "dataset '/particles/id': " + grain + " repeats id " + std::to_string(p.id[i]));
  }
  const auto slots = get_count(f, "/particles", "wall_slots", 0, walls::WallSet::slots);
  if (slots != 0 && slots != walls::WallSet::slots)
    bad(f, "attribute 'wall_slots' of '/particles' is " + std::to_string(slots) + ": 0 or " + std::to_string(walls::WallSet::slots));
  for (std::int64_t k = 0; k < slots; ++k) {
    const std::string path = "/particles/wall_shear_" + std::to_string(k);
    auto col = get_vec3(f, path);
    if (col.empty()) col.resize(p.size());  // an empty store writes none
    if (col.size() != n) bad(f, "dataset '" + path + "' has " + std::to_string(col.size()) + " rows, not the " + std::to_string(n) + " grains");
    require_finite(f, path, col);
    p.wall_shear.push_back(std::move(col));
  }
  const auto pairs = get_count(f, "/neighbors", "pairs", 0, ec ? INT64_MAX : file_bytes / 8);
  s.neighbors.first = get_ints<std::uint32_t>(f, "/neighbors/first", 0, static_cast<std::int64_t>(n) - 1);
  s.neighbors.second = get_ints<std::uint32_t>(f, "/neighbors/second", 0, static_cast<std::int64_t>(n) - 1);
  s.neighbors.shear = get_vec3(f, "/neighbors/shear");
  s.neighbors.x_at_build = get_vec3(f, "/neighbors/x_at_build");
  s.neighbors.builds = get_count(f, "/", "neighbor_builds", 0, kMaxSteps);
  const auto& nb = s.neighbors;
  for (const auto& [name, size] : {std::pair<const char*, std::size_t>{"first", nb.first.size()}, {"second", nb.second.size()}})
    if (size != static_cast<std::size_t>(pairs))
      bad(f, "dataset '/neighbors/" + std::string(name) + "' has " + std::to_string(size) + " rows, but attribute 'pairs' of '/neighbors' says " +
                 std::to_string(pairs));
  for (std::size_t k = 0; k < nb.first.size(); ++k)
    if (nb.first[k] >= nb.second[k] || (k > 0 && nb.first[k] < nb.first[k - 1]))
      bad(f, "datasets '/neighbors/first', '/neighbors/second': pair " + std::to_string(k) +
                 " is not listed as (lower, higher) index in order of the first grain");
  // With friction every pair and every wall slot carries its history; without, none does.
  const bool history = slots != 0;
  if (nb.shear.size() != (history ? nb.first.size() : 0))
    bad(f, "dataset '/neighbors/shear' has " + std::to_string(nb.shear.size()) + " rows, not " +
               std::to_string(history ? nb.first.size() : 0) + " (one per pair with the wall histories of attribute 'wall_slots' of '/particles', else none)");
  require_finite(f, "/neighbors/shear", nb.shear);
  if (!nb.x_at_build.empty() && nb.x_at_build.size() != n)
    bad(f, "dataset '/neighbors/x_at_build' has " + std::to_string(nb.x_at_build.size()) + " rows, not the " + std::to_string(n) + " grains");
  require_finite(f, "/neighbors/x_at_build", nb.x_at_build);
  s.energy = get_energy(f);
  return s;
}

// The fixed blocks as in format 1, and in <g>/blocking the blocking tree ([level][bin] arrays flattened).
void put_block(H5File& f, const std::string& g, const measure::BlockRatio::State& b) {
  f.create_group(g);
  f.set_attribute(g, "blocks", static_cast<std::int64_t>(b.blocks));
  put_doubles(f, g + "/num", b.num);
  put_doubles(f, g + "/den", b.den);
  put_doubles(f, g + "/num_total", b.num_total);
  put_doubles(f, g + "/den_total", b.den_total);
  put_doubles(f, g + "/sum_q", b.sum_q);
  put_doubles(f, g + "/sum_q2", b.sum_q2);
  put_ints(f, g + "/n_q", b.n_q);
  const std::string t = g + "/blocking";
  const measure::BlockingTree::State& s = b.blocking;
  f.create_group(t);
  f.set_attribute(t, "samples", s.samples);
  put_doubles(f, t + "/shift", s.shift);
  put_ints(f, t + "/shift_set", s.shift_set);
  put_doubles(f, t + "/pending_num", s.pending_num);
  put_doubles(f, t + "/pending_den", s.pending_den);
  put_doubles(f, t + "/sum_d", s.sum_d);
  put_doubles(f, t + "/sum_y", s.sum_y);
  put_doubles(f, t + "/sum_yy", s.sum_yy);
  put_doubles(f, t + "/sum_yd", s.sum_yd);
  put_doubles(f, t + "/sum_dd", s.sum_dd);
}

std::vector<double> get_finite_doubles(const H5File& f, const std::string& path) {
  auto v = get_doubles(f, path);
  require_finite(f, path, v);
  return v;
}

measure::BlockRatio::State get_block(const H5File& f, const std::string& g) {
  measure::BlockRatio::State b;
  b.blocks = static_cast<std::size_t>(get_count(f, g, "blocks", 0));
  b.num = get_finite_doubles(f, g + "/num");
  b.den = get_finite_doubles(f, g + "/den");
  b.num_total = get_finite_doubles(f, g + "/num_total");
  b.den_total = get_finite_doubles(f, g + "/den_total");
  b.sum_q = get_finite_doubles(f, g + "/sum_q");
  b.sum_q2 = get_finite_doubles(f, g + "/sum_q2");
  b.n_q = get_ints<std::size_t>(f, g + "/n_q", 0, INT64_MAX);
  const std::string t = g + "/blocking";
  if (!f.exists(t)) return b;  // an empty accumulator (a checkpoint outside the averaging stage)
  measure::BlockingTree::State& s = b.blocking;
  s.samples = get_count(f, t, "samples", 0);
  s.shift = get_finite_doubles(f, t + "/shift");
  s.shift_set = get_ints<std::int64_t>(f, t + "/shift_set", 0, 1);
  s.pending_num = get_finite_doubles(f, t + "/pending_num");
  s.pending_den = get_finite_doubles(f, t + "/pending_den");
  s.sum_d = get_finite_doubles(f, t + "/sum_d");
  s.sum_y = get_finite_doubles(f, t + "/sum_y");
  s.sum_yy = get_finite_doubles(f, t + "/sum_yy");
  s.sum_yd = get_finite_doubles(f, t + "/sum_yd");
  s.sum_dd = get_finite_doubles(f, t + "/sum_dd");
  return b;
}

// Runs a read; the H5File errors (which name the file and the object) become InputErrors: a file that
// cannot be read as a checkpoint is bad input.
template <class Read>
auto as_input(Read read) {
  try {
    return read();
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

// /field attribute `accumulators`: 2 since the blocking analysis (absent before). The averages of an
// older checkpoint cannot be continued.
constexpr std::int64_t kFieldAccumulators = 3;  // 3: with the height profiles

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const SimulationState& s, const std::string& label) {
  AtomicPath out(path);
  {
    H5File f = create_file(out.temp(), "simulation", label);
    put_state(f, s);
    f.close();
  }
  out.commit();
}

SimulationState read_checkpoint(const std::filesystem::path& path, std::string* label) {
  return as_input([&] {
    const H5File f = open_file(path, "simulation", label);
    return get_state(f);
  });
}

void write_cell_checkpoint(const std::filesystem::path& path, const scene::CellCheckpoint& k, const std::string& label) {
  AtomicPath out(path);
  {
    H5File f = create_file(out.temp(), "cell", label);
    put_state(f, k.sim);
    f.create_group("/protocol");
    f.set_attribute("/protocol", "stage", k.stage);
    f.set_attribute("/protocol", "transient_end_step", static_cast<std::int64_t>(k.transient_end_step));
    f.set_attribute("/protocol", "average_end_step", static_cast<std::int64_t>(k.average_end_step));
    write_packing_attributes(f, "/protocol", k.packing);
    f.set_attribute("/protocol", "settle_time", k.settle.time);
    f.set_attribute("/protocol", "settle_ke_per_grain", k.settle.ke_per_grain);
    if (std::isfinite(k.settle.wall_s)) f.set_attribute("/protocol", "settle_wall_s", k.settle.wall_s);
    if (std::isfinite(k.settle.cpu_s)) f.set_attribute("/protocol", "settle_cpu_s", k.settle.cpu_s);
    f.create_group("/field");
    f.set_attribute("/field", "samples", static_cast<std::int64_t>(k.field.samples));
    f.set_attribute("/field", "accumulators", kFieldAccumulators);
    put_block(f, "/field/field", k.field.field);
    put_block(f, "/field/surface", k.field.surface);
    put_block(f, "/field/axial", k.field.axial);
    put_block(f, "/field/torque", k.field.torque);
    put_doubles(f, "/field/volume", k.field.volume);
    put_doubles(f, "/field/field_count", k.field.field_count);
    put_doubles(f, "/field/surface_count", k.field.surface_count);
    put_doubles(f, "/field/axial_count", k.field.axial_count);
    f.set_attribute("/field", "height_samples", static_cast<std::int64_t>(k.field.heights.samples));
    put_doubles(f, "/field/height_volume", k.field.heights.volume);
    put_doubles(f, "/field/height_centres", k.field.heights.centres);
    f.set_attribute("/protocol", "drive_start_step", static_cast<std::int64_t>(k.drive_start_step));
    if (k.observables.every > 0) write_observables(f, k.observables);
    f.close();
  }
  out.commit();
}

scene::CellCheckpoint read_cell_checkpoint(const std::filesystem::path& path, std::string* label) {
  return as_input([&] {
    const H5File f = open_file(path, "cell", label);
    scene::CellCheckpoint k;
    k.sim = get_state(f);
    k.stage = f.read_attribute_string("/protocol", "stage");
    if (k.stage != "pack" && k.stage != "transient" && k.stage != "average" && k.stage != "final")
      bad(f, "attribute 'stage' of '/protocol' is '" + k.stage + "', not pack, transient, average or final");
    k.transient_end_step = get_count(f, "/protocol", "transient_end_step", 0, kMaxSteps);
    k.average_end_step = get_count(f, "/protocol", "average_end_step", k.transient_end_step, kMaxSteps);
    k.packing = read_packing_attributes(f, "/protocol");
    for (const auto& [name, x] : {std::pair<const char*, double>{"bulk_fraction", k.packing.bulk_fraction},
                                  {"surface_height", k.packing.surface_height}, {"top_centre", k.packing.top_centre}})
      if (!std::isfinite(x)) bad(f, "attribute '" + std::string(name) + "' of '/protocol' is not finite");
    get_count(f, "/protocol", "mobile", 0);
    get_count(f, "/protocol", "frozen", 0);
    k.settle.time = get_finite(f, "/protocol", "settle_time");
    k.settle.ke_per_grain = get_finite(f, "/protocol", "settle_ke_per_grain");
    if (f.has_attribute("/protocol", "settle_wall_s")) k.settle.wall_s = get_finite(f, "/protocol", "settle_wall_s");
    if (f.has_attribute("/protocol", "settle_cpu_s")) k.settle.cpu_s = get_finite(f, "/protocol", "settle_cpu_s");
    k.field.samples = get_count(f, "/field", "samples", 0);
    const std::int64_t accumulators =
        f.has_attribute("/field", "accumulators") ? f.read_attribute_int64("/field", "accumulators") : 1;
    if (k.stage == "average" && accumulators != kFieldAccumulators)
      bad(f, "its averages were written by an older shear3d (without the blocking analysis or the height profiles) and "
             "cannot be resumed (attribute 'accumulators' of '/field')");
    k.field.field = get_block(f, "/field/field");
    k.field.surface = get_block(f, "/field/surface");
    k.field.axial = get_block(f, "/field/axial");
    k.field.torque = get_block(f, "/field/torque");
    k.field.volume = get_finite_doubles(f, "/field/volume");
    k.field.field_count = get_finite_doubles(f, "/field/field_count");
    k.field.surface_count = get_finite_doubles(f, "/field/surface_count");
    k.field.axial_count = get_finite_doubles(f, "/field/axial_count");
    if (k.stage == "average") {
      k.field.heights.samples = get_count(f, "/field", "height_samples", 0);
      k.field.heights.volume = get_finite_doubles(f, "/field/height_volume");
      k.field.heights.centres = get_finite_doubles(f, "/field/height_centres");
    }
    // Absent in checkpoints of an older shear3d: the resumed run records its series from there on.
    if (f.has_attribute("/protocol", "drive_start_step"))
      k.drive_start_step = get_count(f, "/protocol", "drive_start_step", 0, k.sim.step);
    if (has_observables(f)) k.observables = read_observables(f);
    return k;
  });
}

}  // namespace dem::io
