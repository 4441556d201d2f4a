// `shear3d import-lammps SPEC [--set ...] --pack PACK.h5 (--grid | --chunks PREFIX --out DIR --id ID)`:
// LAMMPS as a second source of runs (bench/validate-lammps). The run is the spec's cell started from
// PACK (the packing LAMMPS read, as `shear3d export-lammps` wrote it), cut at H as shear3d cuts it.
//   --grid    prints the bins shear3d measures this run on, as shell assignments for
//             bench/lammps/split_bottom_flow.in: nr nh dr dh s_lo s_hi axis every per_block blocks transient
//   --chunks  reads PREFIX.field, PREFIX.surface, PREFIX.axial (fix ave/chunk, one output per block) and
//             writes DIR/run.h5 in shear3d's format: per bin omega = sum N <L_z> / sum N <m r^2> over the
//             blocks, its error from the spread of the blocks' ratios (the fixed-block error, written as
//             both *_err and *_err_fixed: ten blocks are too few for a blocking analysis), tau_int NaN,
//             plateau 0; no height profiles (H_m NaN) and no torque. `shear3d analyze` and `pool` then
//             treat it as any run.
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/revision.hpp"
#include "io/checkpoint.hpp"
#include "io/lammps_chunks.hpp"
#include "io/run_file.hpp"
#include "measure/block_average.hpp"
#include "scene/packing.hpp"
#include "spec/cell_spec.hpp"

namespace dem::app {

namespace {

struct Grid {
  int nr, nh, samples_per_block, blocks;
  long every, transient;
  double surface_height;
  scene::PackingStats packing;
};

Grid grid_of(const scene::CellConfig& c, const std::string& pack) {
  std::string label;
  const scene::CellCheckpoint k = io::read_cell_checkpoint(pack, &label);
  const ParticleStore cut = scene::trim_to_height(k.sim.particles, c.fill_height);
  Grid g;
  g.packing = scene::packing_stats(cut, c.outer_radius, 0.0);
  // As scene/cell_run.cpp's omega_grid and run_cell.
  const double h_max = std::ceil((g.packing.top_centre + 1.0) / c.bin_dh) * c.bin_dh;
  g.nr = std::max(1, static_cast<int>(std::ceil(c.outer_radius / c.bin_dr - 1e-9)));
  g.nh = std::max(1, static_cast<int>(std::ceil(h_max / c.bin_dh - 1e-9)));
  g.surface_height = std::min(c.fill_height, g.packing.top_centre);
  g.every = std::max(1L, c.steps(c.sample_interval));
  g.samples_per_block = static_cast<int>(std::max(1L, std::lround(c.average_time / c.sample_interval / c.blocks)));
  g.blocks = c.blocks;
  g.transient = c.steps(c.transient_time);
  return g;
}

// One fix ave/chunk file into a BlockRatio over `bins` bins, chunk -> bin by `bin_of`.
measure::BlockRatio::Result pool_blocks(const std::filesystem::path& file, std::size_t bins, int blocks,
                                        const std::function<std::size_t(std::size_t)>& bin_of, std::vector<double>& count) {
  const auto data = io::read_lammps_chunks(file, 2);
  if (static_cast<int>(data.size()) != blocks)
    throw InputError(file.string() + ": " + std::to_string(data.size()) + " blocks, the spec averages " + std::to_string(blocks));
  measure::BlockRatio acc(bins);
  count.assign(bins, 0.0);
  for (const auto& b : data) {
    if (b.count.size() != bins) throw InputError(file.string() + ": " + std::to_string(b.count.size()) + " chunks, expected " + std::to_string(bins));
    for (std::size_t c = 0; c < bins; ++c) {
      const std::size_t k = bin_of(c);
      if (b.count[c] > 0.0) acc.add(k, b.count[c] * b.values[c][0], b.count[c] * b.values[c][1]);
      count[k] += b.count[c] / static_cast<double>(blocks);
    }
    acc.end_sample();
    acc.end_block();
  }
  return acc.result();
}

}  // namespace

int import_lammps_command(const ImportLammpsArgs& a) {
  const spec::ResolvedSpec spec = spec::load_cell_spec(a.spec, a.overrides, a.presets);
  const scene::CellConfig& c = spec.config;
  const Grid g = grid_of(c, a.pack);
  if (a.grid) {
    fmt::print("nr={} nh={} dr={} dh={} s_lo={} s_hi={} axis={} every={} per_block={} blocks={} transient={}\n", g.nr, g.nh,
               c.bin_dr, c.bin_dh, g.surface_height - c.surface_depth, g.surface_height, c.axis_radius, g.every,
               g.samples_per_block, g.blocks, g.transient);
    return static_cast<int>(ExitCode::ok);
  }
  if (a.chunks.empty() || a.out_dir.empty() || a.id.empty())
    throw InputError("import-lammps: --chunks, --out and --id are needed (or --grid)");
  const auto nr = static_cast<std::size_t>(g.nr), nh = static_cast<std::size_t>(g.nh);
  scene::CellRunResult r;
  r.config = c;
  r.packing = g.packing;
  r.effects = "LAMMPS gran/hertz/history (bench/lammps/cell.in)";
  r.wall_s = NAN;
  r.particle_steps_per_s = NAN;
  auto& o = r.omega;
  for (std::size_t k = 0; k <= nr; ++k) o.r_edges.push_back(std::min(static_cast<double>(k) * c.bin_dr, c.outer_radius));
  for (std::size_t k = 0; k <= nh; ++k) o.h_edges.push_back(static_cast<double>(k) * c.bin_dh);
  const double nan = NAN;
  // LAMMPS's bin/cylinder chunks run over the radial bins slowest: chunk = ir * n_axial + ih.
  const auto field = pool_blocks(a.chunks + ".field", nr * nh, g.blocks, [&](std::size_t ch) { return (ch % nh) * nr + ch / nh; }, o.count);
  o.omega = field.mean, o.omega_err = field.error_fixed, o.omega_err_fixed = field.error_fixed;
  o.omega_tau_int.assign(nr * nh, nan), o.omega_plateau.assign(nr * nh, 0.0), o.packing_fraction.assign(nr * nh, nan);
  const auto surface = pool_blocks(a.chunks + ".surface", nr, g.blocks, [](std::size_t ch) { return ch; }, o.surface_count);
  o.surface_omega = surface.mean, o.surface_err = surface.error_fixed, o.surface_err_fixed = surface.error_fixed;
  o.surface_tau_int.assign(nr, nan), o.surface_plateau.assign(nr, 0.0);
  o.surface_height = g.surface_height;
  const auto axial = pool_blocks(a.chunks + ".axial", nh, g.blocks, [](std::size_t ch) { return ch; }, o.axial_count);
  o.axial_omega = axial.mean, o.axial_err = axial.error_fixed, o.axial_err_fixed = axial.error_fixed;
  o.axial_tau_int.assign(nh, nan), o.axial_plateau.assign(nh, 0.0);
  o.drive_torque = o.drive_torque_err = o.drive_torque_err_fixed = o.drive_torque_tau_int = nan;
  o.sample_interval = static_cast<double>(g.every) * c.dt;
  o.samples = static_cast<long>(g.blocks) * g.samples_per_block;
  o.blocks = g.blocks;
  o.heights.phi_edges = {0.0};
  o.heights.density_edges = {0.0};
  o.heights.free_surface_height = o.heights.bulk_fraction = nan;

  io::RunMetadata meta;
  meta.code_revision = std::string("LAMMPS, imported by shear3d ") + code_revision();
  meta.spec_text = spec.text;
  meta.spec_path = a.spec;
  meta.seed = c.seed;
  meta.run_id = a.id;
  meta.initial = "lammps chunks " + a.chunks + " from pack " + a.pack;
  std::filesystem::create_directories(a.out_dir);
  io::write_run_file(std::filesystem::path(a.out_dir) / "run.h5", r, meta);
  fmt::print("wrote {}/run.h5 (LAMMPS, {} blocks)\n", a.out_dir, g.blocks);
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
