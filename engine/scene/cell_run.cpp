#include "scene/cell_run.hpp"

#include <chrono>
#include <ctime>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "scene/cell_bottom.hpp"
#include "measure/observables.hpp"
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
  bool reads_grains() const override { return false; }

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

SettleReport settle_cell(Simulation& sim, const CellConfig& c, const ProgressFn& progress) {
  SettleParams sp{c.settle_ke_threshold, 2.0, c.settle_max_time, c.settle_check_interval};
  StageProgress hook(progress, "settle", sim.step(), c.steps(c.settle_max_time));
  return settle(sim, sp, progress ? &hook : nullptr);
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
  s.guard.bottom_top = 0.0;  // h = 0: the tops of the bottom grains, whichever bottom
  s.walls.cylinder = walls::CylinderWall{c.outer_radius};
  // The floor touches the bottom grains' undersides: it only ever meets a grain that got through.
  if (c.floor) s.walls.floor = walls::PlaneWall{-c.bottom_diameter};
  return s;
}

Simulation build_cell(const CellConfig& c, SettleReport* settle_report, const ProgressFn& progress, Domain* domain) {
  Rng rng(c.seed);
  ParticleStore p;
  const std::size_t n_bottom = add_cell_bottom(p, c, rng);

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
  if (domain) sim.distribute(*domain);
  const SettleReport report = settle_cell(sim, c, progress);
  if (settle_report) *settle_report = report;
  sim.reset_particles(trim_to_height(sim.particles(), c.fill_height));
  return sim;
}

Simulation start_cell(const CellConfig& c, const CellStart* start, SettleReport* settle_report,
                      const ProgressFn& progress, Domain* domain) {
  if (!start) return build_cell(c, settle_report, progress, domain);
  Simulation sim = start->make(simulation_params(c));
  if (domain) sim.distribute(*domain);
  SettleReport report = start->settled;
  if (start->settle) report = settle_cell(sim, c, progress);
  if (settle_report) *settle_report = report;
  sim.stop_drive();
  cut_at_fill_height(sim, c);
  return sim;
}

void cut_at_fill_height(Simulation& sim, const CellConfig& c) {
  const auto& p = sim.particles();
  bool above = false;
  for (std::size_t i = p.n_frozen; i < p.n_local() && !above; ++i) above = p.x[i].z > c.fill_height;
  if (sim.any_process(above)) sim.reset_particles(trim_to_height(p, c.fill_height));
}

namespace {

measure::OmegaGrid omega_grid(const CellConfig& c, const PackingStats& packing) {
  measure::OmegaGrid grid;
  grid.r_max = c.outer_radius;
  grid.h_max = std::ceil((packing.top_centre + 1.0) / c.bin_dh) * c.bin_dh;
  grid.dr = c.bin_dr;
  grid.dh = c.bin_dh;
  // The surface layer is the top surface_depth of grain centres below the cut at H (every run is cut at
  // H, so its top layer of centres lies just under it). Not H_s from the packing fraction: in a pack a
  // few grains deep the centre-counted bulk fraction follows the layering and H_s is off by up to 0.6 d.
  grid.surface_height = std::min(c.fill_height, packing.top_centre);
  grid.surface_depth = c.surface_depth;
  grid.axis_radius = c.axis_radius;
  return grid;
}

// Runs `sim` up to global step `end`, handing a checkpoint to the hooks at every global multiple of
// every_steps on the way. Capturing is const, so checkpoints never change a serial trajectory; a
// distributed one is realigned first (Simulation::realign), so that a resumed run continues it exactly.
void run_until(Simulation& sim, long end, const CheckpointHooks& hooks, const std::function<CellCheckpoint()>& snapshot_state) {
  while (sim.step() < end) {
    long n = end - sim.step();
    if (hooks.every_steps > 0 && hooks.save) n = std::min(n, hooks.every_steps - sim.step() % hooks.every_steps);
    sim.run(n);
    if (hooks.every_steps > 0 && hooks.save && sim.step() % hooks.every_steps == 0 && sim.step() < end) {
      sim.realign();
      hooks.save(snapshot_state());
    }
  }
}

// What the time series sample: the averaged field's surface layer and axis, and rings at 0.5, 1 and 1.2 R_s
// (inside the split, at it, and outside it) 1 d wide either side.
measure::ObservableGeometry observable_geometry(const CellConfig& c, const PackingStats& packing) {
  const measure::OmegaGrid grid = omega_grid(c, packing);
  measure::ObservableGeometry g;
  g.surface_height = grid.surface_height;
  g.surface_depth = grid.surface_depth;
  g.axis_radius = grid.axis_radius;
  g.z_bottom = grid.z_bottom;
  g.surface_radii = {0.5 * c.split_radius, c.split_radius, 1.2 * c.split_radius};
  g.surface_window = 1.0;
  return g;
}

}  // namespace

CellRunResult run_cell(const CellConfig& c, const ProgressFn& progress, const SnapshotFn& snapshot,
                       const CheckpointHooks& hooks, const CellStart* start, Domain* domain) {
  // protocol.blocks: the fixed blocks of the earlier error estimate, kept beside the blocking analysis.
  if (c.blocks < 2) throw InputError("measurement needs at least 2 blocks for the fixed-block error estimate");
  // Refused before any work: the budget's sums are serial (Simulation::enable_energy_budget).
  if (c.energy_budget && domain)
    throw InputError("output.energy_budget = true: an energy budget is kept by serial runs only; run without mpirun");
  CellRunResult out;
  out.config = c;
  const auto t_all = Clock::now();
  const std::clock_t cpu_all = std::clock();
  const long sample_every = std::max(1L, c.steps(c.sample_interval));
  const long samples_per_block =
      std::max(1L, static_cast<long>(std::llround(c.average_time / c.sample_interval / c.blocks)));
  const long average_steps = sample_every * samples_per_block * c.blocks;

  // Start, or pick up a checkpoint.
  std::optional<Simulation> sim;
  long transient_end = 0, average_end = 0, drive_start = 0;
  if (hooks.resume) {
    const CellCheckpoint& r = *hooks.resume;
    out.packing = r.packing;
    out.settle = r.settle;
    transient_end = r.transient_end_step;
    average_end = r.average_end_step;
    drive_start = r.drive_start_step;
    sim.emplace(r.sim, simulation_params(c));
    if (domain) sim->distribute(*domain);
    out.resumed_from_step = sim->step();
    out.stages.push_back({"build+settle", 0, 0.0, 0.0});
  } else {
    const auto t_build = Clock::now();
    sim.emplace(start_cell(c, start, &out.settle, progress, domain));
    const bool settled_here = !start || start->settle;
    out.stages.push_back({"build+settle", settled_here ? c.steps(out.settle.time) : 0, seconds_since(t_build), 0.0});
    out.packing = packing_stats(sim->collect(), c.outer_radius, 0.0);
    drive_start = sim->step();
    sim->start_drive(c.omega);
    if (c.energy_budget) sim->enable_energy_budget();  // from the first driven step
    // The averaging starts on a sampling boundary: observers fire on global step numbers.
    transient_end = sim->step() + c.steps(c.transient_time);
    transient_end += (sample_every - transient_end % sample_every) % sample_every;
    average_end = transient_end + average_steps;
  }
  out.effects = sim->forces().describe() + (c.omega != 0.0 ? ", rotating bottom" : "");
  // The sampling interval as stepped (a whole number of steps), for the correlation times.
  measure::OmegaField field(omega_grid(c, out.packing), samples_per_block, static_cast<double>(sample_every) * c.dt);
  // The time series of both driven stages, sampled on global step numbers like the field.
  const long observe_every = c.observables_interval > 0.0 ? std::max(1L, c.steps(c.observables_interval)) : 0;
  measure::ObservableRecorder recorder(observable_geometry(c, out.packing), observe_every, c.energy_budget);
  // A checkpoint of an older shear3d holds no series: this one then starts at the resumed step.
  if (hooks.resume && !hooks.resume->observables.columns.empty()) recorder.restore(hooks.resume->observables);
  auto state = [&](const char* stage) {
    return [&, stage] {
      CellCheckpoint k{stage, sim->capture(), out.packing, out.settle, transient_end, average_end, {}, recorder.series(), drive_start};
      if (std::string(stage) == "average") k.field = field.state();
      return k;
    };
  };

  // One driven stage up to global step `end`, with progress, checkpoints and its timing.
  auto driven_stage = [&](const char* name, long end) {
    const long from = sim->step();
    StageProgress hook(progress, name, from, std::max(0L, end - from));
    if (progress) sim->add_observer(&hook, kProgressEvery);
    if (observe_every > 0) sim->add_observer(&recorder, observe_every);
    const auto t0 = Clock::now();
    run_until(*sim, end, hooks, state(name));
    sim->clear_observers();
    StageTiming t{name, sim->step() - from, seconds_since(t0), 0.0};
    if (!out.stages.empty() && out.stages.back().name == name) {  // a stage extended (averaging to a target)
      t.steps += out.stages.back().steps, t.wall_s += out.stages.back().wall_s;
      out.stages.pop_back();
    }
    t.particle_steps_per_s = t.wall_s > 0 ? static_cast<double>(t.steps) * sim->total_grains() / t.wall_s : 0.0;
    out.stages.push_back(t);
  };

  // Transient: driven flow, discarded.
  driven_stage("transient", transient_end);

  // Average: the field (and snapshots) sample on global step numbers.
  if (hooks.resume && hooks.resume->stage == "average") field.restore(hooks.resume->field);
  SnapshotObserver snap(snapshot);
  auto average_to = [&](long end) {
    sim->add_observer(&field, sample_every);
    if (snapshot && c.snapshot_interval > 0.0) sim->add_observer(&snap, std::max(1L, c.steps(c.snapshot_interval)));
    driven_stage("average", end);
  };
  average_to(average_end);
  out.omega = field.result();
  // Averaging to a target: at the end of each stretch the hook measures the observable's within-run error
  // on the field so far; while it is above the target, the averaging goes on to the time the error's
  // 1/sqrt(T) decay says it needs (10% more, whole fixed blocks, at least one), up to the longest allowed.
  // Every decision is taken on the field at a block boundary, so a resumed run takes the same ones.
  if (!c.target_observable.empty()) {
    const auto t_target = Clock::now();
    const long block_steps = sample_every * samples_per_block;
    const double longest = c.max_average_time > 0.0 ? c.max_average_time : 10.0 * c.average_time;
    const long max_end = transient_end + std::max(average_steps, block_steps * static_cast<long>(std::floor(longest / (block_steps * c.dt))));
    out.target.observable = c.target_observable;
    out.target.target = c.target_error;
    for (;;) {
      out.target.reached = hooks.measure_target ? hooks.measure_target(out) : NAN;
      const long done = average_end - transient_end;
      if (out.target.reached <= c.target_error || average_end >= max_end) break;
      const double need = std::isfinite(out.target.reached) ? done * 1.1 * std::pow(out.target.reached / c.target_error, 2.0) : 2.0 * done;
      // In double and clamped to the longest allowed before it becomes a step count.
      const double blocks = std::max(1.0, std::ceil((need - done) / static_cast<double>(block_steps)));
      const double end = std::min(static_cast<double>(max_end), static_cast<double>(average_end) + blocks * static_cast<double>(block_steps));
      average_end = static_cast<long>(end);
      average_to(average_end);
      out.omega = field.result();
    }
    out.target.met = out.target.reached <= c.target_error;
    out.target.averaged_time = static_cast<double>(average_end - transient_end) * c.dt;
    out.target.extra_wall_s = seconds_since(t_target);
  }
  out.observables = recorder.series();
  out.observables.drive_start_time = static_cast<double>(drive_start) * c.dt;
  out.observables.average_start_time = static_cast<double>(transient_end) * c.dt;
  out.observables.average_end_time = static_cast<double>(average_end) * c.dt;
  out.neighbor_builds = sim->neighbor_builds();
  out.final_state = sim->capture();
  if (const EnergyBudget* e = sim->energy_budget()) out.energy = *e;
  out.wall_s = seconds_since(t_all);
  out.cpu_s = static_cast<double>(std::clock() - cpu_all) / CLOCKS_PER_SEC;
  const double driven_wall = out.stages[1].wall_s + out.stages[2].wall_s;
  const long driven_steps = out.stages[1].steps + out.stages[2].steps;
  out.particle_steps_per_s = driven_wall > 0 ? static_cast<double>(driven_steps) * sim->total_grains() / driven_wall : 0.0;
  return out;
}

}  // namespace dem::scene
