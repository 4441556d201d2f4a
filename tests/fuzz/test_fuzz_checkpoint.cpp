// Fuzzed HDF5 start and checkpoint files (issue 15, item 4). Seeds: the files a small cell run writes
// with the project's writers: cell checkpoints in the transient and averaging stages, its final state
// (state.h5, as `shear3d run` writes it) and a simulation checkpoint. Mutated at byte level (bits
// flipped, bytes set, ranges zeroed, truncated) and at value level through the HDF5 API (datasets and
// attributes deleted, replaced by NaN / 1e308 / negative / 0 / huge values, by the wrong shape or type).
// Every case is refused with an InputError naming the file (and, for a bad value, its dataset or
// attribute), or accepted and valid: a Simulation is built from it and stepped a few steps, ending
// normally or with a clean StabilityError.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/fuzz_cases.hpp"
#include "fuzz/mutator.hpp"
#include "io/checkpoint.hpp"
#include "scene/cell_run.hpp"

namespace dem::fuzz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

scene::CellConfig tiny_cell() {
  scene::CellConfig c;
  c.split_radius = 3.0;
  c.outer_radius = 1.3018 * 3.0;
  c.fill_height = 2.0;
  c.dt = 5.0e-4;
  c.settle_ke_threshold = 1.0e-2;
  c.transient_time = 0.1;
  c.average_time = 0.2;
  c.sample_interval = 0.01;
  c.blocks = 2;
  return c;
}

struct Seed {
  std::string name;       // the file's name in the scratch directory
  bool cell = true;       // read_cell_checkpoint (else read_checkpoint)
  std::string bytes;
  std::vector<std::string> datasets;                         // every dataset
  std::vector<std::pair<std::string, std::string>> attributes;  // (object, name)
  std::vector<std::string> groups;
};

// --- the HDF5 C API, for the value-level mutations ---

class H5 {
 public:
  explicit H5(hid_t id) : id_(id) {}
  ~H5() {
    if (id_ >= 0) {
      switch (H5Iget_type(id_)) {
        case H5I_FILE: H5Fclose(id_); break;
        case H5I_DATASET: H5Dclose(id_); break;
        case H5I_GROUP: H5Gclose(id_); break;
        case H5I_ATTR: H5Aclose(id_); break;
        case H5I_DATATYPE: H5Tclose(id_); break;
        case H5I_DATASPACE: H5Sclose(id_); break;
        default: H5Oclose(id_); break;
      }
    }
  }
  H5(const H5&) = delete;
  H5& operator=(const H5&) = delete;
  hid_t get() const { return id_; }

 private:
  hid_t id_;
};

void list_objects(const std::string& file, Seed& s) {
  H5 f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  ASSERT_GE(f.get(), 0);
  std::vector<std::string> paths{"/"};
  H5Lvisit(f.get(), H5_INDEX_NAME, H5_ITER_NATIVE,
           [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
             static_cast<std::vector<std::string>*>(data)->push_back(std::string("/") + name);
             return 0;
           },
           &paths);
  for (const auto& p : paths) {
    H5 o(H5Oopen(f.get(), p.c_str(), H5P_DEFAULT));
    if (H5Iget_type(o.get()) == H5I_DATASET) s.datasets.push_back(p);
    else s.groups.push_back(p);
    std::vector<std::string> names;
    H5Aiterate2(o.get(), H5_INDEX_NAME, H5_ITER_NATIVE, nullptr,
                [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
                  static_cast<std::vector<std::string>*>(data)->push_back(name);
                  return 0;
                },
                &names);
    for (const auto& n : names) s.attributes.push_back({p, n});
  }
}

// Replaces the object at `path` by a dataset of `dims` (empty: scalar) holding `data` (doubles or int64s).
void put_doubles(hid_t f, const std::string& path, const std::vector<hsize_t>& dims, const std::vector<double>& data) {
  if (H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(f, path.c_str(), H5P_DEFAULT);
  H5 space(dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  H5 ds(H5Dcreate2(f, path.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!data.empty()) H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
}
void put_int64s(hid_t f, const std::string& path, const std::vector<hsize_t>& dims, const std::vector<std::int64_t>& data) {
  if (H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(f, path.c_str(), H5P_DEFAULT);
  H5 space(dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  H5 ds(H5Dcreate2(f, path.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  if (!data.empty()) H5Dwrite(ds.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
}
void put_string_dataset(hid_t f, const std::string& path, const std::string& text) {
  if (H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0) H5Ldelete(f, path.c_str(), H5P_DEFAULT);
  H5 type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), text.size() + 1);
  H5 space(H5Screate(H5S_SCALAR));
  H5 ds(H5Dcreate2(f, path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str());
}

// An attribute replaced: scalar double, int64, string, or an int64 array.
void put_attr(hid_t f, const std::string& object, const std::string& name, hid_t file_type, hid_t mem_type,
              const void* value, hsize_t n = 0) {
  H5 o(H5Oopen(f, object.c_str(), H5P_DEFAULT));
  if (o.get() < 0) return;
  if (H5Aexists(o.get(), name.c_str()) > 0) H5Adelete(o.get(), name.c_str());
  H5 space(n == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
  H5 a(H5Acreate2(o.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT));
  H5Awrite(a.get(), mem_type, value);
}
void put_attr_string(hid_t f, const std::string& object, const std::string& name, const std::string& text) {
  H5 type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.get(), text.size() + 1);
  put_attr(f, object, name, type.get(), type.get(), text.c_str());
}

H5T_class_t class_of_dataset(hid_t f, const std::string& path) {
  H5 ds(H5Dopen2(f, path.c_str(), H5P_DEFAULT));
  H5 t(H5Dget_type(ds.get()));
  return H5Tget_class(t.get());
}
std::vector<hsize_t> dims_of(hid_t f, const std::string& path) {
  H5 ds(H5Dopen2(f, path.c_str(), H5P_DEFAULT));
  H5 sp(H5Dget_space(ds.get()));
  const int rank = H5Sget_simple_extent_ndims(sp.get());
  std::vector<hsize_t> d(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(sp.get(), d.data(), nullptr);
  return d;
}
std::size_t count_of(const std::vector<hsize_t>& d) {
  std::size_t n = 1;
  for (hsize_t x : d) n *= static_cast<std::size_t>(x);
  return n;
}

// One value-level mutation of the file at `path`; returns what it did and the object it touched.
std::pair<std::string, std::string> mutate_values(const std::string& path, const Seed& s, Mutator& m) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5 f(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
  static const std::vector<double> odd_doubles = {kNaN, kInf, -kInf, 1e308, -1e308, -1.0, 0.0, -0.0, 1e-320, 1e18, 4294967296.0, 0.5};
  static const std::vector<std::int64_t> odd_ints = {-1, 0, 1, 2, 3, 7, 255, 256, 1LL << 31, 1LL << 32, (1LL << 32) + 1, 1LL << 40,
                                                    std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::min()};
  const int kind = static_cast<int>(m.below(10));
  if (kind <= 5 && !s.datasets.empty()) {
    const std::string ds = m.pick(s.datasets);
    const bool floating = class_of_dataset(f.get(), ds) == H5T_FLOAT;
    const auto dims = dims_of(f.get(), ds);
    const std::size_t n = count_of(dims);
    if (n > (1u << 24)) return {"nothing (" + ds + " was given a huge extent already)", ""};
    std::vector<double> d(n);
    std::vector<std::int64_t> k(n);
    {
      H5 h(H5Dopen2(f.get(), ds.c_str(), H5P_DEFAULT));
      if (n > 0) H5Dread(h.get(), floating ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                         floating ? static_cast<void*>(d.data()) : static_cast<void*>(k.data()));
    }
    switch (kind) {
      case 0:  // deleted
        H5Ldelete(f.get(), ds.c_str(), H5P_DEFAULT);
        return {"delete dataset " + ds, ds};
      case 1:
      case 2: {  // one element (or all) replaced by an odd value
        const bool all = m.chance(20);
        const std::size_t at = m.below(n);
        if (floating) {
          const double x = m.pick(odd_doubles);
          for (std::size_t i = 0; i < n; ++i)
            if (all || i == at) d[i] = x;
          put_doubles(f.get(), ds, dims, d);
          return {(all ? "all of " : "element " + std::to_string(at) + " of ") + ds + " = " + std::to_string(x), ds};
        }
        const std::int64_t x = m.chance(30) && n > 1 ? k[m.below(n)] : m.pick(odd_ints);  // sometimes a duplicate
        for (std::size_t i = 0; i < n; ++i)
          if (all || i == at) k[i] = x;
        put_int64s(f.get(), ds, dims, k);
        return {(all ? "all of " : "element " + std::to_string(at) + " of ") + ds + " = " + std::to_string(x), ds};
      }
      case 3: {  // the wrong shape
        std::vector<hsize_t> nd = dims;
        const int shape = static_cast<int>(m.below(8));
        if (shape == 0 && !nd.empty() && nd[0] > 0) nd[0] -= 1;
        else if (shape == 1 && !nd.empty()) nd[0] += 1;
        else if (shape == 2 && nd.size() == 2) nd[1] = m.chance(50) ? 2 : 4;
        else if (shape == 3) nd = {static_cast<hsize_t>(n)};
        else if (shape == 4 && nd.size() == 2) nd = {nd[1], nd[0]};
        else if (shape == 5) nd = {};
        else if (shape == 6 && !nd.empty()) nd[0] = 0;
        else nd.push_back(1);
        const std::size_t nn = count_of(nd);
        std::vector<double> dd(nn, 0.5);
        std::vector<std::int64_t> kk(nn, 0);
        for (std::size_t i = 0; i < std::min(n, nn); ++i) dd[i] = d[i], kk[i] = k[i];
        if (floating) put_doubles(f.get(), ds, nd, dd);
        else put_int64s(f.get(), ds, nd, kk);
        std::string text;
        for (hsize_t x : nd) text += "[" + std::to_string(x) + "]";
        return {ds + " reshaped to " + (text.empty() ? "scalar" : text), ds};
      }
      case 4: {  // the wrong type: a string, or integers for doubles and back
        if (m.chance(30)) {
          put_string_dataset(f.get(), ds, "not numbers");
          return {ds + " replaced by a string", ds};
        }
        if (floating) {
          std::vector<std::int64_t> as(n);
          for (std::size_t i = 0; i < n; ++i) as[i] = static_cast<std::int64_t>(std::isfinite(d[i]) ? d[i] : 0);
          put_int64s(f.get(), ds, dims, as);
          return {ds + " stored as integers", ds};
        }
        std::vector<double> as(n);
        for (std::size_t i = 0; i < n; ++i) as[i] = static_cast<double>(k[i]) + (m.chance(50) ? 0.5 : 0.0);
        put_doubles(f.get(), ds, dims, as);
        return {ds + " stored as doubles", ds};
      }
      default: {  // huge extent, no data written (the reader must not allocate it)
        std::vector<hsize_t> nd = dims.empty() ? std::vector<hsize_t>{1} : dims;
        nd[0] = m.chance(50) ? (1ULL << 40) : (1ULL << 28);
        if (floating) put_doubles(f.get(), ds, nd, {});
        else put_int64s(f.get(), ds, nd, {});
        return {ds + " with extent " + std::to_string(nd[0]) + " rows and no data", ds};
      }
    }
  }
  if (kind <= 8 && !s.attributes.empty()) {
    const auto& [object, name] = m.pick(s.attributes);
    H5 o(H5Oopen(f.get(), object.c_str(), H5P_DEFAULT));
    H5 a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT));
    H5 t(H5Aget_type(a.get()));
    const H5T_class_t cls = H5Tget_class(t.get());
    const std::string what = "attribute '" + name + "' of '" + object + "'";
    if (kind == 6) {
      H5Adelete(o.get(), name.c_str());
      return {"delete " + what, name};
    }
    if (kind == 7) {  // an odd value of its own type
      if (cls == H5T_INTEGER) {
        const std::int64_t x = m.pick(odd_ints);
        put_attr(f.get(), object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &x);
        return {what + " = " + std::to_string(x), name};
      }
      if (cls == H5T_FLOAT) {
        const double x = m.pick(odd_doubles);
        put_attr(f.get(), object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &x);
        return {what + " = " + std::to_string(x), name};
      }
      static const std::vector<std::string> texts = {"", "garbage", "pack", "transient", "average", "final", "simulation",
                                                     "cell", "shear3d-checkpoint", std::string(300, 'x')};
      const std::string x = m.pick(texts);
      put_attr_string(f.get(), object, name, x);
      return {what + " = \"" + x + "\"", name};
    }
    // the wrong type: a string for a number, a double for an integer, an array for a scalar
    const int how = static_cast<int>(m.below(3));
    if (how == 0 || cls == H5T_STRING) {
      if (cls == H5T_STRING) {
        const double x = 1.0;
        put_attr(f.get(), object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &x);
        return {what + " stored as a number", name};
      }
      put_attr_string(f.get(), object, name, "12");
      return {what + " stored as a string", name};
    }
    if (how == 1) {
      const double x = m.pick(std::vector<double>{kNaN, 2.5, 1e300, -3.0});
      put_attr(f.get(), object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &x);
      return {what + " stored as the double " + std::to_string(x), name};
    }
    const std::vector<std::int64_t> xs = {1, 2, 3};
    put_attr(f.get(), object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, xs.data(), 3);
    return {what + " stored as an array of 3", name};
  }
  // a group deleted, or replaced by a dataset
  std::vector<std::string> groups;
  for (const auto& g : s.groups)
    if (g != "/") groups.push_back(g);
  if (groups.empty()) return {"nothing", ""};
  const std::string g = m.pick(groups);
  H5Ldelete(f.get(), g.c_str(), H5P_DEFAULT);
  if (m.chance(50)) {
    put_doubles(f.get(), g, {3}, {1.0, 2.0, 3.0});
    return {"group " + g + " replaced by a dataset", g};
  }
  return {"delete group " + g, g};
}

// The simulation a start or checkpoint file continues: the cell's parameters, frictionless if the file
// carries no contact history (a run with friction refuses such a start: apps/start_state.cpp).
SimulationParams params_for(const SimulationState& s) {
  scene::CellConfig c = tiny_cell();
  if (s.particles.wall_shear.empty() && s.neighbors.shear.empty()) c.contact.mu = c.contact.mu_wall = 0.0;
  return scene::simulation_params(c);
}

class FuzzCheckpoint : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new ScratchDir("checkpoint");
    const scene::CellConfig c = tiny_cell();
    std::vector<scene::CellCheckpoint> saved;
    scene::CheckpointHooks hooks;
    hooks.every_steps = 100;
    hooks.save = [&](const scene::CellCheckpoint& k) { saved.push_back(k); };
    scene::CellRunResult r = scene::run_cell(c, {}, {}, hooks);
    const scene::CellCheckpoint* transient = nullptr;
    const scene::CellCheckpoint* average = nullptr;
    for (const auto& k : saved) {
      if (k.stage == "transient" && !transient) transient = &k;
      if (k.stage == "average") average = &k;  // the last: the fewest steps left
    }
    ASSERT_NE(transient, nullptr);
    ASSERT_NE(average, nullptr);
    const fs::path dir = scratch_->path();
    io::write_cell_checkpoint(dir / "transient.h5", *transient, "seed");
    io::write_cell_checkpoint(dir / "average.h5", *average, "seed");
    const scene::CellCheckpoint final_state{"final", r.final_state, r.packing, r.settle, 0, 0, {}, {}, 0};
    io::write_cell_checkpoint(dir / "state.h5", final_state, "seed");
    io::write_checkpoint(dir / "simulation.h5", r.final_state, "seed");
    seeds_ = new std::vector<Seed>;
    for (const auto& [name, cell] : std::vector<std::pair<std::string, bool>>{
             {"average.h5", true}, {"transient.h5", true}, {"state.h5", true}, {"simulation.h5", false}}) {
      Seed s{name, cell, slurp(dir / name), {}, {}, {}};
      list_objects((dir / name).string(), s);
      seeds_->push_back(std::move(s));
    }
  }
  static void TearDownTestSuite() {
    delete seeds_;
    delete scratch_;
  }

  // Reads `file` as the seed's kind, then checks the contract; `object` is what a value mutation touched.
  static void check_case(const fs::path& file, const Seed& seed, const std::string& object, Tally& tally,
                         const std::string& mutation) {
    trace(mutation);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      SimulationState state;
      if (seed.cell) {
        std::string label;
        scene::CellCheckpoint k = io::read_cell_checkpoint(file, &label);
        state = std::move(k.sim);
      } else {
        state = io::read_checkpoint(file);
      }
      try {
        Simulation sim(state, params_for(state));
        sim.run(5);
      } catch (const StabilityError&) {  // a clean diagnosis of a state that cannot run
      }
      tally.accepted();
      trace("accepted");
    } catch (const InputError& e) {
      const std::string msg = e.what();
      trace(msg);
      if (msg.find(file.string()) == std::string::npos)
        tally.bug("refused without naming the file: " + msg, mutation, "");
      else if (!object.empty() && msg.find('\'') == std::string::npos && msg.find("attribute") == std::string::npos)
        tally.bug("refused without naming a dataset or attribute: " + msg, mutation, "");
      else
        tally.refused();
    } catch (const std::exception& e) {
      tally.bug(std::string("threw something other than an InputError or StabilityError: ") + e.what(), mutation, "");
    } catch (...) {
      tally.bug("threw a non-std exception", mutation, "");
    }
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(5)) tally.bug("took over 5 s", mutation, "");
  }

  static ScratchDir* scratch_;
  static std::vector<Seed>* seeds_;
};
ScratchDir* FuzzCheckpoint::scratch_ = nullptr;
std::vector<Seed>* FuzzCheckpoint::seeds_ = nullptr;

TEST_F(FuzzCheckpoint, SeedsAreValid) {
  for (const Seed& s : *seeds_) {
    Tally tally("seed " + s.name);
    check_case(scratch_->path() / s.name, s, "", tally, "none");
    EXPECT_EQ(tally.bugs(), 0);
    EXPECT_GT(s.datasets.size(), 10u) << s.name;
  }
}

// Inputs the fuzzer found mishandled, fixed at the reader (io/checkpoint.cpp): each must now be an
// InputError naming the file and what is wrong in it.
TEST_F(FuzzCheckpoint, Regressions) {
  const fs::path file = scratch_->path() / "regression.h5";
  auto refusal = [&](const std::string& seed, const std::function<void(hid_t)>& edit) -> std::string {
    for (const Seed& s : *seeds_)
      if (s.name == seed) spit(file, s.bytes);
    {
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      H5 f(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
      edit(f.get());
    }
    try {
      (void)io::read_cell_checkpoint(file);
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(file.string() + ": ", 0) == 0 || m.rfind("HDF5 (" + file.string() + ")", 0) == 0, true) << m;
      return m;
    } catch (const std::exception& e) {
      return std::string("not an InputError: ") + e.what();
    }
    return "accepted";
  };
  const std::int64_t minus_one = -1, huge = std::numeric_limits<std::int64_t>::max();
  const double nan = kNaN;
  // A truncated file: HDF5's error was a std::runtime_error.
  spit(file, (*seeds_)[0].bytes.substr(0, (*seeds_)[0].bytes.size() / 2));
  EXPECT_THROW((void)io::read_cell_checkpoint(file), InputError);
  // A missing attribute: the same.
  EXPECT_NE(refusal("average.h5", [](hid_t f) { H5Adelete_by_name(f, "/field/axial", "blocks", H5P_DEFAULT); })
                .find("cannot open attribute 'blocks' of '/field/axial'"),
            std::string::npos);
  // n_frozen beyond the grains (NaN reads as a huge count): a segmentation fault in the first step.
  EXPECT_NE(refusal("state.h5", [&](hid_t f) { put_attr(f, "/", "n_frozen", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &nan); })
                .find("attribute 'n_frozen' of '/' is "),
            std::string::npos);
  EXPECT_NE(refusal("state.h5", [&](hid_t f) { put_attr(f, "/", "n_frozen", H5T_STD_I64LE, H5T_NATIVE_INT64, &minus_one); })
                .find("attribute 'n_frozen' of '/' is -1"),
            std::string::npos);
  // wall_slots = 2^63 - 1: a column of grains allocated per slot, without end.
  EXPECT_NE(refusal("state.h5", [&](hid_t f) { put_attr(f, "/particles", "wall_slots", H5T_STD_I64LE, H5T_NATIVE_INT64, &huge); })
                .find("attribute 'wall_slots' of '/particles'"),
            std::string::npos);
  // A column of another length: "particle columns have inconsistent lengths", naming neither.
  EXPECT_NE(refusal("state.h5", [](hid_t f) {
              auto d = dims_of(f, "/particles/inv_mass");
              put_doubles(f, "/particles/inv_mass", {d[0] - 1}, std::vector<double>(d[0] - 1, 1.0));
            }).find("dataset '/particles/inv_mass' has "),
            std::string::npos);
  // A family that is none (7), a negative radius, a repeated id: accepted.
  auto set_element = [](const char* path, std::size_t at, double x) {
    return [=](hid_t f) {
      const auto d = dims_of(f, path);
      const bool floating = class_of_dataset(f, path) == H5T_FLOAT;
      std::vector<double> v(count_of(d));
      std::vector<std::int64_t> k(count_of(d));
      {
        H5 h(H5Dopen2(f, path, H5P_DEFAULT));
        H5Dread(h.get(), floating ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                floating ? static_cast<void*>(v.data()) : static_cast<void*>(k.data()));
      }
      if (floating) v[at] = x, put_doubles(f, path, d, v);
      else k[at] = static_cast<std::int64_t>(x), put_int64s(f, path, d, k);
    };
  };
  EXPECT_NE(refusal("state.h5", set_element("/particles/family", 3, 7)).find("dataset '/particles/family': element 3 is 7"),
            std::string::npos);
  EXPECT_NE(refusal("state.h5", set_element("/particles/radius", 5, -1.0)).find("dataset '/particles/radius': grain 5"),
            std::string::npos);
  EXPECT_NE(refusal("state.h5", set_element("/particles/id", 1, 0)).find("repeats id 0"),
            std::string::npos);
  // A pair of a grain the file does not have: Simulation threw std::invalid_argument.
  EXPECT_NE(refusal("average.h5", set_element("/neighbors/second", 0, 1e6)).find("dataset '/neighbors/second': element 0"),
            std::string::npos);
  // step = 2^63 - 1: the next step overflowed the step counter (UBSan: signed integer overflow).
  EXPECT_NE(refusal("state.h5", [&](hid_t f) { put_attr(f, "/", "step", H5T_STD_I64LE, H5T_NATIVE_INT64, &huge); })
                .find("attribute 'step' of '/' is 9223372036854775807, outside 0..9007199254740992"),
            std::string::npos);
  // A dataset claiming 2^40 rows (no data): std::bad_alloc while reading it.
  EXPECT_NE(refusal("state.h5", [](hid_t f) { put_doubles(f, "/particles/x", {1ULL << 40, 3}, {}); })
                .find("dataset '/particles/x' claims "),
            std::string::npos);
}

TEST_F(FuzzCheckpoint, ByteLevelMutationsAreRefusedLocatedOrValid) {
  Mutator m(kSeed + 5);
  Tally tally("HDF5 checkpoints, byte level (bits flipped, bytes set, truncated)");
  const int n = case_count(2500);
  const fs::path file = scratch_->path() / "case.h5";
  for (int i = 0; i < n; ++i) {
    const Seed& seed = (*seeds_)[static_cast<std::size_t>(i) % seeds_->size()];
    spit(file, m.bytes(seed.bytes));
    check_case(file, seed, "", tally, "case " + std::to_string(i) + ", " + seed.name + ": " + m.describe());
  }
  EXPECT_EQ(tally.bugs(), 0);
}

TEST_F(FuzzCheckpoint, ValueLevelMutationsAreRefusedLocatedOrValid) {
  Mutator m(kSeed + 6);
  Tally tally("HDF5 checkpoints, value level (datasets and attributes replaced, resized, retyped, deleted)");
  const int n = case_count(2500);
  const fs::path file = scratch_->path() / "case.h5";
  for (int i = 0; i < n; ++i) {
    const Seed& seed = (*seeds_)[static_cast<std::size_t>(i) % seeds_->size()];
    spit(file, seed.bytes);
    std::pair<std::string, std::string> what = mutate_values(file.string(), seed, m);
    if (m.chance(15)) {  // sometimes two at once
      const auto second = mutate_values(file.string(), seed, m);
      what.first += "; " + second.first;
    }
    check_case(file, seed, what.second, tally, "case " + std::to_string(i) + ", " + seed.name + ": " + what.first);
  }
  EXPECT_EQ(tally.bugs(), 0);
}

}  // namespace
}  // namespace dem::fuzz
