#include "io/checkpoint.hpp"

#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/revision.hpp"
#include "io/atomic_file.hpp"
#include "io/packing_attributes.hpp"
#include "io/h5_file.hpp"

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

// Anything wrong in a file is an InputError naming the file and the dataset or attribute (the H5File
// errors name them too, and become InputErrors in as_input below).
[[noreturn]] void bad(const H5File& f, const std::string& what) { throw InputError(f.path().string() + ": " + what); }

std::vector<Vec3> get_vec3(const H5File& f, const std::string& path) {
  std::vector<Vec3> out;
  if (!f.exists(path)) return out;
  const auto a = f.read_doubles(path);
  if (a.dims.size() != 2 || a.dims[1] != 3) bad(f, "dataset '" + path + "' is not [N][3]");
  out.resize(a.dims[0]);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {a.values[3 * i], a.values[3 * i + 1], a.values[3 * i + 2]};
  return out;
}
std::vector<double> get_doubles(const H5File& f, const std::string& path) {
  return f.exists(path) ? f.read_doubles(path).values : std::vector<double>{};
}
template <class T>
std::vector<T> get_ints(const H5File& f, const std::string& path) {
  std::vector<T> out;
  if (!f.exists(path)) return out;
  for (std::int64_t x : f.read_int64s(path).values) out.push_back(static_cast<T>(x));
  return out;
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

SimulationState get_state(const H5File& f) {
  SimulationState s;
  s.step = f.read_attribute_int64("/", "step");
  s.drive.omega = f.read_attribute_double("/", "drive_omega");
  s.drive.start_step = f.read_attribute_int64("/", "drive_start_step");
  s.rebuilds_since_sort = f.read_attribute_int64("/", "rebuilds_since_sort");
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
  p.id = get_ints<std::uint32_t>(f, "/particles/id");
  for (std::int64_t fam : get_ints<std::int64_t>(f, "/particles/family")) p.family.push_back(static_cast<Family>(fam));
  p.n_frozen = static_cast<std::size_t>(f.read_attribute_int64("/", "n_frozen"));
  const auto slots = f.read_attribute_int64("/particles", "wall_slots");
  for (std::int64_t k = 0; k < slots; ++k) {
    auto col = get_vec3(f, "/particles/wall_shear_" + std::to_string(k));
    if (col.empty()) col.resize(p.size());
    p.wall_shear.push_back(std::move(col));
  }
  const auto n = static_cast<std::size_t>(f.read_attribute_int64("/particles", "grains"));
  const std::pair<const char*, std::size_t> columns[] = {
      {"x", p.x.size()}, {"v", p.v.size()}, {"w", p.w.size()}, {"f", p.f.size()}, {"t", p.t.size()},
      {"x_ref", p.x_ref.size()}, {"radius", p.radius.size()}, {"mass", p.mass.size()}, {"inv_mass", p.inv_mass.size()},
      {"inv_inertia", p.inv_inertia.size()}, {"id", p.id.size()}, {"family", p.family.size()}};
  for (const auto& [name, size] : columns)
    if (size != n)
      bad(f, "dataset '/particles/" + std::string(name) + "' has " + std::to_string(size) + " rows, but attribute 'grains' of '/particles' says " +
                 std::to_string(n) + (size == 0 ? " (missing?)" : ""));
  s.neighbors.first = get_ints<std::uint32_t>(f, "/neighbors/first");
  s.neighbors.second = get_ints<std::uint32_t>(f, "/neighbors/second");
  s.neighbors.shear = get_vec3(f, "/neighbors/shear");
  s.neighbors.x_at_build = get_vec3(f, "/neighbors/x_at_build");
  s.neighbors.builds = f.read_attribute_int64("/", "neighbor_builds");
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

measure::BlockRatio::State get_block(const H5File& f, const std::string& g) {
  measure::BlockRatio::State b;
  b.blocks = static_cast<std::size_t>(f.read_attribute_int64(g, "blocks"));
  b.num = get_doubles(f, g + "/num");
  b.den = get_doubles(f, g + "/den");
  b.num_total = get_doubles(f, g + "/num_total");
  b.den_total = get_doubles(f, g + "/den_total");
  b.sum_q = get_doubles(f, g + "/sum_q");
  b.sum_q2 = get_doubles(f, g + "/sum_q2");
  b.n_q = get_ints<std::size_t>(f, g + "/n_q");
  const std::string t = g + "/blocking";
  if (!f.exists(t)) return b;  // an empty accumulator (a checkpoint outside the averaging stage)
  measure::BlockingTree::State& s = b.blocking;
  s.samples = f.read_attribute_int64(t, "samples");
  s.shift = get_doubles(f, t + "/shift");
  s.shift_set = get_ints<std::int64_t>(f, t + "/shift_set");
  s.pending_num = get_doubles(f, t + "/pending_num");
  s.pending_den = get_doubles(f, t + "/pending_den");
  s.sum_d = get_doubles(f, t + "/sum_d");
  s.sum_y = get_doubles(f, t + "/sum_y");
  s.sum_yy = get_doubles(f, t + "/sum_yy");
  s.sum_yd = get_doubles(f, t + "/sum_yd");
  s.sum_dd = get_doubles(f, t + "/sum_dd");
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
    k.transient_end_step = f.read_attribute_int64("/protocol", "transient_end_step");
    k.average_end_step = f.read_attribute_int64("/protocol", "average_end_step");
    k.packing = read_packing_attributes(f, "/protocol");
    k.settle.time = f.read_attribute_double("/protocol", "settle_time");
    k.settle.ke_per_grain = f.read_attribute_double("/protocol", "settle_ke_per_grain");
    if (f.has_attribute("/protocol", "settle_wall_s")) k.settle.wall_s = f.read_attribute_double("/protocol", "settle_wall_s");
    if (f.has_attribute("/protocol", "settle_cpu_s")) k.settle.cpu_s = f.read_attribute_double("/protocol", "settle_cpu_s");
    k.field.samples = f.read_attribute_int64("/field", "samples");
    const std::int64_t accumulators =
        f.has_attribute("/field", "accumulators") ? f.read_attribute_int64("/field", "accumulators") : 1;
    if (k.stage == "average" && accumulators != kFieldAccumulators)
      bad(f, "its averages were written by an older shear3d (without the blocking analysis or the height profiles) and "
             "cannot be resumed (attribute 'accumulators' of '/field')");
    k.field.field = get_block(f, "/field/field");
    k.field.surface = get_block(f, "/field/surface");
    k.field.axial = get_block(f, "/field/axial");
    k.field.torque = get_block(f, "/field/torque");
    k.field.volume = get_doubles(f, "/field/volume");
    k.field.field_count = get_doubles(f, "/field/field_count");
    k.field.surface_count = get_doubles(f, "/field/surface_count");
    k.field.axial_count = get_doubles(f, "/field/axial_count");
    if (k.stage == "average") {
      k.field.heights.samples = f.read_attribute_int64("/field", "height_samples");
      k.field.heights.volume = get_doubles(f, "/field/height_volume");
      k.field.heights.centres = get_doubles(f, "/field/height_centres");
    }
    return k;
  });
}

}  // namespace dem::io
