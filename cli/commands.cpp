#include "cli/commands.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <unistd.h>

#include "cli/cost_estimate.hpp"
#include "pipeline/figure_numbers.hpp"
#include "cli/progress.hpp"
#include "cli/run_log.hpp"
#include "cli/start_state.hpp"
#include "core/error.hpp"
#include "core/revision.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/field_xdmf.hpp"
#include "io/lammps_data.hpp"
#include "io/run_file.hpp"
#include "io/snapshot_writer.hpp"
#include "io/text_file.hpp"
#include "scene/cell_run.hpp"
#include "sim/domain.hpp"
#include "spec/cell_spec.hpp"
#include "steady/steady_check.hpp"

namespace dem::app {

bool SpecArgs::writes() const { return !domain || domain->rank() == 0; }

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// The CPU's model name (/proc/cpuinfo), "" where the system does not say.
std::string cpu_model() {
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      std::string v = line.substr(line.find(':') + 1);
      return v.substr(std::min(v.size(), v.find_first_not_of(' ')));
    }
  return "";
}

// The process's peak resident set (VmHWM in /proc/self/status), 0 where the system does not say.
double peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0.0;
      status >> kib;
      return kib * 1024.0;
    }
    status.ignore(1 << 20, '\n');
  }
  return 0.0;
}

scene::ProgressFn progress_fn(Progress& progress) {
  return [&progress](const std::string& stage, long done, long total, const Simulation& sim) {
    // The energy is a sum over all processes: every process computes it, whichever prints.
    const std::string note = stage == "settle" ? fmt::format("KE/grain {:.2e} m g d", sim.kinetic_energy_per_mobile()) : "";
    progress.update(stage, done, total, sim.total_grains(), sim.time(), note);
  };
}

}  // namespace

namespace {
void require_id(const std::string& what, const std::string& id, const std::string& expected) {
  if (!expected.empty() && id != expected)
    throw InputError("the spec resolves to " + what + " id " + id + ", but " + expected +
                     " was expected: the plan is stale (make reproduce re-plans)");
}
}  // namespace

int run_command(const RunArgs& a) {
  const spec::ResolvedSpec spec = spec::load_cell_spec(a.spec, a.overrides, a.presets);
  require_id("run", spec.run_id, a.expect_id);
  const std::filesystem::path dir(a.out_dir);
  std::filesystem::create_directories(dir);
  const auto run_path = dir / "run.h5";
  const auto failure_path = dir / "run.failed.txt";
  const auto checkpoint_path = dir / "checkpoint.h5";
  const auto state_path = dir / "state.h5";
  const auto final_path = dir / "final.h5";  // the final state for ParaView (H5MD + XDMF), one frame
  // Temp files of a process that was killed while writing are litter: the files they were to replace
  // are either absent or complete.
  if (a.writes())
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().filename().string().find(".tmp.") != std::string::npos) std::filesystem::remove(e.path());
  // A checkpoint left by an interrupted run with this run id (the same physics) is resumed; one of
  // another run is not.
  std::optional<scene::CellCheckpoint> resume;
  if (std::filesystem::exists(checkpoint_path)) {
    std::string label;
    try {
      scene::CellCheckpoint k = io::read_cell_checkpoint(checkpoint_path, &label);
      if (label == spec.run_id) resume = std::move(k);
      else if (a.writes()) fmt::print(stderr, "note: {} belongs to another run (id {}, this one {}); starting afresh\n",
                      checkpoint_path.string(), label, spec.run_id);
    } catch (const std::exception& e) {
      if (a.writes()) fmt::print(stderr, "note: ignoring unreadable checkpoint {}: {}\n", checkpoint_path.string(), e.what());
    }
    if (!resume && a.writes()) std::filesystem::remove(checkpoint_path);
  }
  // Every process must make the same choice (one that could not read the file would start afresh).
  if (a.domain && a.domain->any(!resume)) resume.reset();
  if (resume && a.writes()) fmt::print(stderr, "resuming from {} at step {} ({})\n", checkpoint_path.string(), resume->sim.step, resume->stage);
  // The start is read (and checked) before anything of an earlier result is removed: bad input loses nothing.
  Progress progress(a.quiet || !a.writes(), 30.0, a.label);
  const scene::CellConfig& cc = spec.config;
  progress.set_plan({{"settle", cc.steps(cc.settle_max_time)}, {"transient", cc.steps(cc.transient_time)}, {"average", cc.steps(cc.average_time)}});
  const std::filesystem::path packs = a.packs_dir.empty() ? dir.parent_path() / "packs" : std::filesystem::path(a.packs_dir);
  // A resumed run needs no start: its checkpoint holds the grains.
  const RunStart start = resume ? RunStart{{}, "checkpoint"} : load_start(spec, packs, progress_fn(progress), a.domain);
  // An earlier result must not pass for this run's if this one fails.
  if (a.writes()) {
    std::filesystem::remove(run_path);
    std::filesystem::remove(state_path);
    std::filesystem::remove(failure_path);
    std::filesystem::remove(dir / "snapshots.h5");
    std::filesystem::remove(io::H5mdSnapshotWriter::xdmf_path(dir / "snapshots.h5"));
    std::filesystem::remove(final_path);
    std::filesystem::remove(io::H5mdSnapshotWriter::xdmf_path(final_path));
    std::filesystem::remove(io::field_xdmf_path(run_path));
  }

  io::RunMetadata meta;
  meta.code_revision = code_revision();
  meta.spec_text = spec.text;
  meta.spec_path = a.spec;
  meta.command_line = a.command_line;
  meta.started_utc = utc_now();
  meta.seed = spec.config.seed;
  meta.run_id = spec.run_id;
  meta.processes = a.domain ? a.domain->ranks() : 1;

  meta.initial = resume ? "resumed from " + checkpoint_path.string() : start.description;
  RunLog log{dir / "run.log", {}};
  if (a.writes()) log.start(spec.run_id, meta.code_revision, meta.command_line, meta.started_utc, meta.initial, meta.spec_path, spec.text);
  std::unique_ptr<io::H5mdSnapshotWriter> snapshots;
  scene::SnapshotFn snapshot = [&](const Simulation& sim) {
    if (!a.writes()) return;
    if (!snapshots)
      snapshots = std::make_unique<io::H5mdSnapshotWriter>(dir / "snapshots.h5", sim.all_particles(), "shear3d", code_revision());
    snapshots->append(sim.all_particles(), sim.step(), sim.time());
  };
  scene::CheckpointHooks hooks;
  hooks.every_steps = spec.config.checkpoint_interval > 0 ? spec.config.steps(spec.config.checkpoint_interval) : 0;
  hooks.save = [&](const scene::CellCheckpoint& k) {
    if (a.writes()) io::write_cell_checkpoint(checkpoint_path, k, spec.run_id);
  };
  hooks.resume = resume ? &*resume : nullptr;
  // Averaging to a target: the observable's error is what `shear3d analyze` would report for the field so
  // far, so it is measured the same way: the partial result written as a run file (every process its own,
  // all alike: each holds the whole field), analysed, removed.
  if (!spec.config.target_observable.empty()) {
    const FigureNumber* q = figure_number(spec.config.target_observable);
    if (!q || !*q->error) throw InputError("protocol.target_error: '" + spec.config.target_observable + "' has no within-run error");
    hooks.measure_target = [&, q](const scene::CellRunResult& partial) {
      const auto check = dir / fmt::format("target-check.{}.tmp.h5", static_cast<long>(::getpid()));
      io::RunMetadata m = meta;
      m.finished_utc = utc_now();
      io::write_run_file(check, partial, m);
      const nlohmann::json j = analyse_run_file(check.string());
      std::filesystem::remove(check);
      const double scale = q->per_rs ? 1.0 / spec.config.split_radius : 1.0;
      const double e = analysed(j, q->fit, q->error) * scale;
      if (a.writes())
        fmt::print(stderr, "{}target: {} error {:.3g} after {:.1f} tau averaged (target {:.3g})\n", a.label.empty() ? "" : a.label + ": ",
                   q->name, e, static_cast<double>(partial.omega.samples) * partial.omega.sample_interval, spec.config.target_error);
      return e;
    };
  }
  scene::CellRunResult result;
  try {
    result = scene::run_cell(spec.config, progress_fn(progress), snapshot, hooks, start.start ? &*start.start : nullptr, a.domain);
  } catch (const StabilityError& e) {  // distributed: thrown on every process alike (Simulation::run)
    progress.finish();
    if (snapshots) snapshots->close();  // keep the frames leading up to the failure
    if (a.writes()) io::write_text_atomically(failure_path, std::string(e.what()) + "\n");
    if (a.writes()) log.fail(std::string("stability guard: ") + e.what(), utc_now());
    throw;
  } catch (const std::exception& e) {  // any other failure is recorded too, so a batch summary can say so
    progress.finish();
    // Distributed, it may have struck one process only: that one records it (the job is then ended).
    io::write_text_atomically(failure_path, std::string(e.what()) + "\n");
    if (a.writes()) log.fail(e.what(), utc_now());
    throw;
  }
  progress.finish();
  if (snapshots) snapshots->close();
  if (!a.writes()) return static_cast<int>(ExitCode::ok);  // the first process writes and reports
  meta.finished_utc = utc_now();
  if (a.domain) meta.command_line += fmt::format("  [{} MPI processes]", a.domain->ranks());
  // The final state first: run.h5 is what marks the run done.
  scene::CellCheckpoint final_state{"final", std::move(result.final_state), result.packing, result.settle, 0, 0, {}, {}, 0};
  io::write_cell_checkpoint(state_path, final_state, spec.run_id);
  {
    io::H5mdSnapshotWriter final_frame(final_path, final_state.sim.particles, "shear3d", code_revision());
    final_frame.append(final_state.sim.particles, final_state.sim.step, final_state.sim.step * spec.config.dt);
    final_frame.close();
  }
  io::write_run_file(run_path, result, meta);
  io::write_field_xdmf(run_path);  // after run.h5: it never points at a missing file
  std::filesystem::remove(checkpoint_path);  // the run is complete: nothing left to resume
  const std::string steady = steady::check_steady_state(result.observables).line();
  log.finish(result, meta.finished_utc, steady);

  const auto& pk = result.packing;
  fmt::print("grains: {} mobile + {} frozen; packing fraction {:.3f}; surface height H_s = {:.2f} d ({:.3f} R_s)\n",
             pk.mobile, pk.frozen, pk.bulk_fraction, pk.surface_height, pk.surface_height / spec.config.split_radius);
  fmt::print("effects: {}\nstarted from: {}\n", result.effects, meta.initial);
  for (const auto& s : result.stages)
    fmt::print("  {:<13} {:>9} steps {:8.1f} s  {:.3g} particle-steps/s\n", s.name, s.steps, s.wall_s, s.particle_steps_per_s);
  fmt::print("steady state: {}\n", steady);
  fmt::print("wrote {} and {}  (wall {:.1f} s)\n", run_path.string(), log.path.string(), result.wall_s);
  fmt::print("wrote {}, {} and {} (open in ParaView with the XDMF Reader)\n", final_path.string(),
             io::H5mdSnapshotWriter::xdmf_path(final_path).string(), io::field_xdmf_path(run_path).string());
  if (snapshots) fmt::print("wrote {} and {}\n", snapshots->path().string(), io::H5mdSnapshotWriter::xdmf_path(snapshots->path()).string());
  if (!result.target.observable.empty()) {
    const auto& t = result.target;
    fmt::print("target: {} error {:.3g} {} {:.3g} after {:.1f} tau averaged ({:.1f} s past protocol.average_time)\n", t.observable,
               t.reached, t.met ? "<=" : "still above", t.target, t.averaged_time, t.extra_wall_s);
    if (!t.met) {
      fmt::print(stderr, "error: the target {} <= {:.3g} was not reached within protocol.max_average_time ({:.1f} tau averaged, error "
                         "{:.3g}); the run is kept in {}\n", t.observable, t.target, t.averaged_time, t.reached, run_path.string());
      return static_cast<int>(ExitCode::failure);
    }
  }
  return static_cast<int>(ExitCode::ok);
}

int bench_command(const BenchArgs& a) {
  const spec::ResolvedSpec spec = spec::load_cell_spec(a.spec, a.overrides, a.presets);
  Progress progress(a.quiet || !a.writes());
  // The spec's start, as a run would have it: benchmarks of a given packing (bench/compare-lammps) set
  // initial.source = "state" so that another code can be run on the very same grains.
  const RunStart start = load_start(spec, a.packs_dir, progress_fn(progress), a.domain);
  Simulation sim = scene::start_cell(spec.config, start.start ? &*start.start : nullptr, nullptr, progress_fn(progress), a.domain);
  progress.finish();
  sim.start_drive(spec.config.omega);
  sim.run(a.warmup);
  std::vector<double> walls;
  const long builds_before = sim.neighbor_builds();
  const double grains = static_cast<double>(sim.total_grains());
  const DomainTimes before = a.domain ? a.domain->times() : DomainTimes{};
  for (int r = 0; r < a.repeats; ++r) {
    if (a.domain) a.domain->barrier();  // the processes start the clock together
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(a.steps);
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (a.domain) wall = a.domain->max(wall);  // the run takes as long as its slowest process
    walls.push_back(wall);
    if (a.writes())
      fmt::print("repeat {}: {} steps in {:.3f} s: {:.4g} particle-steps/s\n", r + 1, a.steps, walls.back(),
                 a.steps * grains / walls.back());
  }
  std::vector<double> sorted = walls;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  // Per-process figures summed over the processes (collective: before any process returns).
  auto total = [&](double local) { return a.domain ? a.domain->sum(local) : local; };
  // Pairs across a cut are listed (and touch) on both of their processes and count twice.
  auto count = [&](double local) { return static_cast<long long>(std::llround(total(local))); };
  const double peak_rss = total(peak_resident_bytes());
  const long long mobile = count(static_cast<double>(sim.particles().n_mobile()));
  const long long listed = count(static_cast<double>(sim.neighbors().size()));
  const long long contacts = count(static_cast<double>(sim.last_contacts().contacts));
  const long long ghosts = count(static_cast<double>(sim.particles().n_ghost));
  // Communication per timed step, the slowest process's and the mean (bench/README.md, cost model).
  nlohmann::json comm;
  if (a.domain) {
    const DomainTimes now = a.domain->times();
    const double steps_timed = static_cast<double>(a.steps) * a.repeats;
    auto per_step = [&](double after, double start) {
      const double mine = (after - start) / steps_timed;
      return nlohmann::json{{"max", a.domain->max(mine)}, {"mean", a.domain->sum(mine) / a.domain->ranks()}};
    };
    comm["ghost_update_s_per_step"] = per_step(now.ghost_updates, before.ghost_updates);
    comm["reduction_s_per_step"] = per_step(now.reductions, before.reductions);
    comm["redistribution_s_per_step"] = per_step(now.redistribution, before.redistribution);
    comm["ghost_bytes_per_step"] = a.domain->sum(now.ghost_bytes - before.ghost_bytes) / steps_timed;
    comm["local_grains_max"] = a.domain->max(static_cast<double>(sim.particles().n_local()));
    comm["local_grains_mean"] = grains / a.domain->ranks();
  }
  if (!a.writes()) return static_cast<int>(ExitCode::ok);
  nlohmann::json j;
  j["particles"] = sim.total_grains();
  j["mobile"] = mobile;
  j["ranks"] = a.domain ? a.domain->ranks() : 1;
  if (a.domain) {
    j["ghosts"] = ghosts;
    j["communication"] = comm;
  }
  j["steps"] = a.steps;
  j["repeats"] = a.repeats;
  j["wall_s"] = median;
  j["wall_s_all"] = walls;
  j["particle_steps_per_s"] = a.steps * grains / median;
  j["peak_rss_bytes"] = peak_rss;  // all processes together
  // What a step works through (for the cost model in bench/README.md): listed pairs and grain-grain
  // contacts at the end, list builds during the timed steps.
  j["listed_pairs"] = listed;
  j["contacts"] = contacts;
  j["neighbor_builds"] = sim.neighbor_builds() - builds_before;
  j["started_from"] = start.description;
  j["effects"] = sim.forces().describe() + (spec.config.omega != 0.0 ? ", rotating bottom" : "");
  j["code_revision"] = code_revision();
  // What the numbers were measured with: the CPU, and the contact batches' instruction set and width.
  j["cpu"] = cpu_model();
  j["simd"] = SHEAR3D_SIMD_NAME;
  j["simd_lanes"] = contact_batch_lanes();
  j["spec"] = spec.source;
  if (!a.record.empty()) io::write_text_atomically(a.record, j.dump(2) + "\n");
  fmt::print("{}\n", j.dump());
  return static_cast<int>(ExitCode::ok);
}

int check_command(const SpecArgs& a) {
  const spec::ResolvedSpec spec = spec::load_cell_spec(a.spec, a.overrides, a.presets);
  const scene::CellConfig& c = spec.config;
  const CostEstimate e = estimate_cost(c);
  const auto sp = scene::simulation_params(c);
  const auto forces = make_force_field(sp.contact, sp.walls, sp.gravity);
  fmt::print("# resolved spec ({})\n{}\n", spec.source, spec.text);
  fmt::print("# scene\n");
  fmt::print("run id: {}\n", spec.run_id);
  if (spec.initial.source == scene::InitialSource::pack) fmt::print("pack id: {}\n", spec.pack_id);
  fmt::print("effects: {}{}\n", forces->describe(), c.omega != 0.0 ? ", rotating bottom" : "");
  if (c.bottom == "rings") fmt::print("bottom: rings, {:.0f} frozen grains\n", e.frozen);
  else fmt::print("bottom: {}, about {:.0f} frozen grains (laid with the pack; `shear3d bottom` measures it)\n", c.bottom, e.frozen);
  fmt::print("mobile grains: about {:.0f} (fill height {:.2f} d = {:.3f} R_s at packing fraction 0.58)\n", e.mobile,
             c.fill_height, c.fill_height / c.split_radius);
  fmt::print("steps: settle <= {}, transient {}, average {} (dt = {} tau)\n", e.settle_steps_max, e.transient_steps,
             e.average_steps, c.dt);
  fmt::print("driven particle-steps: {:.3g}\n", e.driven_particle_steps);
  if (const auto speed = measured_speed(a.argv0))
    fmt::print("expected wall time of the driven stages: {:.0f} s at {:.3g} particle-steps/s, measured by {}\n",
               e.driven_particle_steps / speed->particle_steps_per_s, speed->particle_steps_per_s, speed->source);
  else
    fmt::print("expected wall time: unknown until this machine's speed is measured (`make bench` writes {})\n",
               speed_file_path(a.argv0));
  return static_cast<int>(ExitCode::ok);
}

int pack_command(const PackArgs& a) {
  const spec::ResolvedSpec spec = spec::load_cell_spec(a.spec, a.overrides, a.presets);
  require_id("pack", spec.pack_id, a.expect_id);
  const std::filesystem::path out = a.out.empty() ? pack_file(a.packs_dir, spec) : std::filesystem::path(a.out);
  Progress progress(a.quiet || !a.writes());
  const auto t0 = std::chrono::steady_clock::now();
  // A pack that cannot be settled (unstable, or not settled in time) leaves PACK.failed.txt with the
  // reason, as a run leaves run.failed.txt: a study reports its runs with that diagnosis.
  const std::filesystem::path failure = out.string() + ".failed.txt";
  try {
    make_pack(spec, out, progress_fn(progress), a.domain);
  } catch (const std::exception& e) {
    if (a.writes()) {
      std::filesystem::create_directories(out.parent_path().empty() ? "." : out.parent_path());
      io::write_text_atomically(failure, std::string(e.what()) + "\n");
    }
    throw;
  }
  if (a.writes()) std::filesystem::remove(failure);
  progress.finish();
  if (!a.writes()) return static_cast<int>(ExitCode::ok);
  fmt::print("wrote {} (pack {}, H = {:.4g} d, {:.1f} s)\n", out.string(), spec.pack_id, spec.initial.pack_height,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return static_cast<int>(ExitCode::ok);
}

int export_lammps_command(const std::string& state_file, const std::string& out) {
  std::string label;
  const scene::CellCheckpoint k = io::read_cell_checkpoint(state_file, &label);
  io::write_lammps_data(out, k.sim.particles,
                        "shear3d " + k.stage + " " + label + " at step " + std::to_string(k.sim.step) + " (" + code_revision() + ")");
  fmt::print("wrote {}: {} grains ({} frozen); types 1 mobile, 2 frozen rotating, 3 frozen static\n", out,
             k.sim.particles.size(), k.sim.particles.n_frozen);
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
