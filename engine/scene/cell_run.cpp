#include "scene/cell_run.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "scene/bottom_layer.hpp"
#include "scene/insertion.hpp"

namespace dem::scene {

long CellConfig::steps(double time) const { return static_cast<long>(std::llround(time / dt)); }

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Forwards the step loop's observer calls to a ProgressFn for one stage.
class StageProgress final : public Observer {
 public:
  StageProgress(const ProgressFn& fn, std::string stage, long start, long total)
      : fn_(fn), stage_(std::move(stage)), start_(start), total_(total) {}
  void observe(const Simulation& sim) override {
    if (fn_) fn_(stage_, sim.step() - start_, total_, sim);
  }

 private:
  const ProgressFn& fn_;
  std::string stage_;
  long start_, total_;
};

class SnapshotObserver final : public Observer {
 public:
  explicit SnapshotObserver(const SnapshotFn& fn) : fn_(fn) {}
  void observe(const Simulation& sim) override { fn_(sim); }

 private:
  const SnapshotFn& fn_;
};

constexpr long kProgressEvery = 2000;  // steps between progress callbacks

StageTiming timed_run(Simulation& sim, const std::string& name, long steps, const ProgressFn& progress) {
  StageProgress hook(progress, name, sim.step(), steps);
  if (progress) sim.add_observer(&hook, kProgressEvery);
  const auto t0 = Clock::now();
  sim.run(steps);
  StageTiming t{name, steps, seconds_since(t0), 0.0};
  t.particle_steps_per_s = t.wall_s > 0 ? static_cast<double>(steps) * sim.particles().size() / t.wall_s : 0.0;
  sim.clear_observers();
  return t;
}

}  // namespace

SimulationParams simulation_params(const CellConfig& c) {
  SimulationParams s;
  s.dt = c.dt;
  s.gravity = {0.0, 0.0, -c.gravity};
  s.skin = c.skin;
  s.sort_every_rebuilds = c.sort_every_rebuilds;
  s.contact = c.contact;
  s.guard = c.guard;
  s.walls.cylinder = walls::CylinderWall{c.outer_radius};
  // The floor touches the bottom grains' undersides: it only ever meets a grain that got through.
  if (c.floor) s.walls.floor = walls::PlaneWall{-c.bottom_diameter};
  return s;
}

Simulation build_cell(const CellConfig& c, SettleReport* settle_report, const ProgressFn& progress) {
  Rng rng(c.seed);
  ParticleStore p;
  BottomLayerParams bottom{c.split_radius, c.outer_radius, c.bottom_diameter, -0.5 * c.bottom_diameter};
  const std::size_t n_bottom = add_ring_bottom(p, bottom, rng, 0);

  // Enough grains for the fill height at a settled packing fraction of ~0.60, plus a margin; the
  // surplus is trimmed away after settling.
  const double d_max = c.diameter * (1.0 + c.polydispersity);
  const double mean_volume = std::numbers::pi / 6.0 * std::pow(c.diameter, 3) * (1.0 + c.polydispersity * c.polydispersity);
  const double r_in = c.outer_radius - 0.5 * d_max;
  const double volume = std::numbers::pi * r_in * r_in * (c.fill_height + d_max);
  InsertionParams ins;
  ins.container_radius = c.outer_radius;
  ins.z_min = 0.5 * d_max + 0.05 * c.diameter;
  ins.count = static_cast<std::size_t>(std::ceil(1.12 * 0.60 * volume / mean_volume));
  ins.diameter = c.diameter;
  ins.polydispersity = c.polydispersity;
  insert_grains(p, ins, rng, static_cast<std::uint32_t>(n_bottom));

  Simulation sim(std::move(p), simulation_params(c));
  SettleParams sp{c.settle_ke_threshold, 2.0, c.settle_max_time, c.settle_check_interval};
  StageProgress hook(progress, "settle", sim.step(), c.steps(c.settle_max_time));
  const SettleReport report = settle(sim, sp, progress ? &hook : nullptr);
  if (settle_report) *settle_report = report;

  ParticleStore trimmed = trim_to_height(sim.particles(), c.fill_height);
  sim.reset_particles(std::move(trimmed));
  return sim;
}

CellRunResult run_cell(const CellConfig& c, const ProgressFn& progress, const SnapshotFn& snapshot) {
  if (c.blocks < 2) throw InputError("measurement needs at least 2 blocks for an error estimate");
  CellRunResult out;
  out.config = c;
  const auto t_all = Clock::now();

  const auto t_build = Clock::now();
  Simulation sim = build_cell(c, &out.settle, progress);
  out.stages.push_back({"build+settle", c.steps(out.settle.time), seconds_since(t_build), 0.0});
  out.packing = packing_stats(sim.particles(), c.outer_radius, 0.0);
  out.effects = sim.forces().describe() + (c.omega != 0.0 ? ", rotating bottom" : "");

  sim.start_drive(c.omega);
  out.stages.push_back(timed_run(sim, "transient", c.steps(c.transient_time), progress));

  const long sample_every = std::max(1L, c.steps(c.sample_interval));
  const long samples_per_block =
      std::max(1L, static_cast<long>(std::llround(c.average_time / c.sample_interval / c.blocks)));
  measure::OmegaGrid grid;
  grid.r_max = c.outer_radius;
  grid.h_max = std::ceil((out.packing.top_centre + 1.0) / c.bin_dh) * c.bin_dh;
  grid.dr = c.bin_dr;
  grid.dh = c.bin_dh;
  grid.surface_height = out.packing.surface_height;
  grid.surface_depth = c.surface_depth;
  grid.axis_radius = c.axis_radius;
  measure::OmegaField field(grid, samples_per_block);
  // Observers fire on global step numbers: extend the transient to a sampling boundary first, so that
  // the averaging samples the same steps however the run was reached.
  const long pad = (sample_every - sim.step() % sample_every) % sample_every;
  sim.run(pad);
  out.stages.back().steps += pad;
  const long average_steps = sample_every * samples_per_block * c.blocks;
  sim.add_observer(&field, sample_every);
  SnapshotObserver snap(snapshot);
  if (snapshot && c.snapshot_interval > 0.0) sim.add_observer(&snap, std::max(1L, c.steps(c.snapshot_interval)));
  StageProgress hook(progress, "average", sim.step(), average_steps);
  if (progress) sim.add_observer(&hook, kProgressEvery);
  const auto t_avg = Clock::now();
  sim.run(average_steps);
  StageTiming avg{"average", average_steps, seconds_since(t_avg), 0.0};
  avg.particle_steps_per_s = avg.wall_s > 0 ? static_cast<double>(average_steps) * sim.particles().size() / avg.wall_s : 0.0;
  out.stages.push_back(avg);
  sim.clear_observers();
  out.omega = field.result();
  out.neighbor_builds = sim.neighbor_builds();
  out.wall_s = seconds_since(t_all);
  const auto& tr = out.stages[1];
  const double driven_wall = tr.wall_s + avg.wall_s;
  out.particle_steps_per_s =
      driven_wall > 0 ? static_cast<double>(tr.steps + average_steps) * sim.particles().size() / driven_wall : 0.0;
  return out;
}

}  // namespace dem::scene
