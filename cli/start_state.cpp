#include "cli/start_state.hpp"

#include <chrono>
#include <ctime>

#include <fmt/core.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/lammps_data.hpp"
#include "scene/packing.hpp"

namespace dem::app {

namespace {

scene::CellConfig pack_config(const spec::ResolvedSpec& spec) {
  scene::CellConfig c = spec.config;
  c.fill_height = spec.initial.pack_height;
  return c;
}

// A cell checkpoint (a pack, a run's final state, a mid-run checkpoint) as a start: continued bit for bit.
// A file from elsewhere (`foreign`) gets its neighbour list rebuilt with this run's skin (histories kept
// by grain id), and an incompatible contact-history setting is bad input. The start makes one
// simulation, taking the checkpoint's grains and freeing the rest of it (a copy would double the
// memory of the start: the paper's cell is 1.7e5 grains).
scene::CellStart start_from(std::shared_ptr<scene::CellCheckpoint> k, bool foreign, const std::string& file) {
  scene::CellStart s;
  s.settled = k->settle;
  s.make = [k, foreign, file](const SimulationParams& params) mutable {
    if (!k) throw std::logic_error("a start from a file makes one simulation");
    SimulationState state = std::move(k->sim);
    k.reset();
    try {
      Simulation sim(std::move(state), params);
      if (foreign) sim.relist_particles();
      return sim;
    } catch (const std::invalid_argument& e) {
      throw InputError("initial.file '" + file + "': its contact state does not fit this spec (friction on/off?): " + e.what());
    }
  };
  return s;
}

// The grains of a start file must belong to this cell: the disk's grains inside R_s, the resting ones
// outside, everything inside the wall. A file made for another cell would otherwise run as a hybrid.
void check_fits_cell(const ParticleStore& p, const scene::CellConfig& c, const std::string& file) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = std::hypot(p.x[i].x, p.x[i].y);
    const char* what = nullptr;
    if (p.family[i] == Family::frozen_rotating && r >= c.split_radius) what = "a disk grain outside R_s";
    else if (p.family[i] == Family::frozen_static && r < c.split_radius) what = "a resting bottom grain inside R_s";
    else if (r > c.outer_radius) what = "a grain outside the cylinder wall";
    if (what)
      throw InputError("initial.file '" + file + "': grain " + std::to_string(p.id[i]) + " at r = " + std::to_string(r) +
                       " d is " + what + " of this spec (R_s = " + std::to_string(c.split_radius) +
                       " d, R_out = " + std::to_string(c.outer_radius) + " d): the file was made for another cell");
  }
}

scene::CellCheckpoint read_start_file(const std::string& file, std::string* label) {
  try {
    return io::read_cell_checkpoint(file, label);
  } catch (const std::runtime_error& e) {
    throw InputError("initial.file '" + file + "': not a pack, state.h5 or checkpoint of shear3d: " + e.what());
  }
}

}  // namespace

std::filesystem::path pack_file(const std::filesystem::path& dir, const spec::ResolvedSpec& spec) {
  return dir / (spec.pack_id + ".h5");
}

void make_pack(const spec::ResolvedSpec& spec, const std::filesystem::path& path, const scene::ProgressFn& progress,
               Domain* domain) {
  const scene::CellConfig c = pack_config(spec);
  scene::CellCheckpoint k;
  k.stage = "pack";
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  Simulation sim = scene::build_cell(c, &k.settle, progress, domain);
  k.settle.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  k.settle.cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  k.packing = scene::packing_stats(sim.collect(), c.outer_radius, 0.0);
  k.sim = sim.capture();
  if (!domain || domain->rank() == 0) {
    std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
    io::write_cell_checkpoint(path, k, spec.pack_id);
  }
  if (domain) domain->barrier();  // the others read it next
}

RunStart load_start(const spec::ResolvedSpec& spec, const std::filesystem::path& packs_dir,
                    const scene::ProgressFn& progress, Domain* domain) {
  const auto& init = spec.initial;
  RunStart out;
  switch (init.source) {
    case scene::InitialSource::settle:
      out.description = "settle";
      return out;
    case scene::InitialSource::pack: {
      const auto path = pack_file(packs_dir, spec);
      std::string label;
      std::shared_ptr<scene::CellCheckpoint> k;
      bool cached = std::filesystem::exists(path);
      if (domain) cached = !domain->any(!cached);  // all make it, or none
      if (cached) {
        k = std::make_shared<scene::CellCheckpoint>(io::read_cell_checkpoint(path, &label));
        if (label != spec.pack_id)
          throw std::runtime_error(path.string() + " holds pack " + label + ", not " + spec.pack_id +
                                   ": the pack cache is corrupt; delete the file");
      } else {
        if (!domain || domain->rank() == 0)
          fmt::print(stderr, "settling the shared pack {} (H = {:.3g} d) into {}\n", spec.pack_id, init.pack_height, path.string());
        make_pack(spec, path, progress, domain);
        k = std::make_shared<scene::CellCheckpoint>(io::read_cell_checkpoint(path, &label));
      }
      out.start = start_from(k, false, path.string());
      out.description = "pack " + spec.pack_id + " (" + path.string() + ")";
      return out;
    }
    case scene::InitialSource::state: {
      std::string label;
      auto k = std::make_shared<scene::CellCheckpoint>(read_start_file(init.file, &label));
      check_fits_cell(k->sim.particles, spec.config, init.file);
      out.start = start_from(k, true, init.file);
      out.description = "state " + init.file + " (" + k->stage + " of " + label + ", step " + std::to_string(k->sim.step) + ")";
      return out;
    }
    case scene::InitialSource::lammps: {
      io::LammpsTypeMap types{init.lammps_types, spec.config.split_radius};
      auto store = std::make_shared<ParticleStore>(io::read_lammps_data(init.file, types));
      check_fits_cell(*store, spec.config, init.file);
      scene::CellStart s;
      s.settle = true;  // a packing made elsewhere may still be moving, or be settled under another law
      s.make = [store](const SimulationParams& params) mutable {
        if (!store) throw std::logic_error("a start from a file makes one simulation");
        ParticleStore grains = std::move(*store);
        store.reset();
        return Simulation(std::move(grains), params);
      };
      out.start = std::move(s);
      out.description = "lammps " + init.file;
      return out;
    }
  }
  throw std::logic_error("load_start: unknown initial source");
}

}  // namespace dem::app
