// shear3d: split-bottom Couette cell simulations (Cheng et al., PRL 96, 038001 (2006)).
//   shear3d run SPEC --out DIR [--preset FILE ...] [--set key=value ...]   simulate, write DIR/run.h5
//   shear3d pack SPEC [--out FILE]                      settle the shared pack runs are cut from
//   shear3d plan [EXPERIMENTS] --preset P [--results DIR]   the batch as a makefile (make reproduce)
//   shear3d plan [EXPERIMENTS] --study ACCURACY.toml    the accuracy-cost study's batch (make accuracy)
//   shear3d accuracy RESULTS/plan.json                  its table (ACCURACY.md, accuracy.json) and plot
//   shear3d target RESULTS/plan.json R_c=0.01           does the study meet a target standard error?
//   shear3d figure RESULTS/<fig>/plan.json               gather a figure's runs
//   shear3d summary RESULTS/plan.json --since T          runs done / reused / failed after a batch
//   shear3d analyze DIR/run.h5                           omega_0, R_c, W, a, sigma as JSON
//   shear3d pool RESULTS/plan.json LABEL                 a fill height's realisations pooled (ensemble/LABEL.json)
//   shear3d view DIR [--out PNG]                         the final state drawn (grains coloured by omega/Omega, cut open)
//   shear3d export-lammps STATE.h5 --out FILE.data      a packing for LAMMPS (read_data, atom_style sphere)
//   shear3d bench SPEC [--steps N] [--set ...]          throughput of the driven cell; last line JSON
//   shear3d check SPEC [--set ...]                      validate and print the resolved scene
//   shear3d keys [--figures]                            every spec key (or figure setting) with unit and default
//   shear3d --version                                    the version and the code revision
// Exit codes: 0 ok, 1 failure, 2 bad input (spec, options), 3 the run became unstable.
// Under mpirun (or srun), run, pack and bench share the simulation among the processes (MPI domain
// decomposition); the first process writes and prints. Any failure ends every process with its code.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <filesystem>

#include "cli/batch.hpp"
#include "pipeline/registry.hpp"
#include "cli/commands.hpp"
#include "cli/view_command.hpp"
#include "core/error.hpp"
#include "core/revision.hpp"
#include "mpi/mpi_session.hpp"
#include "spec/cell_spec.hpp"

namespace {

// A subcommand reading a cell spec: SPEC, then --preset and --set as everywhere.
CLI::App* spec_command(CLI::App& cli, const char* name, const char* help, dem::app::SpecArgs& a) {
  auto* c = cli.add_subcommand(name, help);
  c->add_option("spec", a.spec, "cell spec (TOML)")->required()->check(CLI::ExistingFile);
  c->add_option("--preset", a.presets, "partial spec merged over SPEC (repeatable, in order)")->check(CLI::ExistingFile);
  c->add_option("--set", a.overrides, "override a spec key: section.key=value (repeatable)");
  return c;
}

// The physics library is built for one instruction set (CMake SHEAR3D_SIMD, the widest the building
// machine runs): on a CPU without it, say so instead of dying of an illegal instruction. This file is
// built for the x86-64 baseline, so the check itself runs anywhere.
void require_the_built_instruction_set() {
  const std::string built = SHEAR3D_SIMD_NAME;
  const bool ok = built == "avx512"  ? __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")
                  : built == "avx2" ? __builtin_cpu_supports("avx2")
                                    : true;
  if (!ok) {
    std::fprintf(stderr, "shear3d was built for %s (SHEAR3D_SIMD), which this CPU lacks: rebuild on this machine, or "
                         "configure with -DSHEAR3D_SIMD=avx2 or sse2\n", built.c_str());
    std::exit(static_cast<int>(dem::ExitCode::failure));
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace dem;
  require_the_built_instruction_set();
  const mpi::Session mpi(argc, argv);
  CLI::App cli{"shear3d: granular shear in a split-bottom Couette cell (DEM, reduced units d = m = g = 1)"};
  cli.require_subcommand(1);
  // The version of CMake's project() (SHEAR3D_VERSION) and the code revision the build recorded.
  cli.set_version_flag("--version", [] { return std::string("shear3d ") + SHEAR3D_VERSION + " (revision " + code_revision() + ")"; });

  app::RunArgs run;
  auto* run_cmd = spec_command(cli, "run", "simulate one cell and write DIR/run.h5", run);
  run_cmd->add_option("--out", run.out_dir, "output directory")->required();
  run_cmd->add_option("--packs", run.packs_dir, "cache of shared settled packs (initial.source = \"pack\"); default DIR/../packs");
  run_cmd->add_option("--label", run.label, "prefix of the progress lines (batches)");
  run_cmd->add_option("--expect-id", run.expect_id, "fail (exit 2) unless the spec resolves to this run id (batches)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress on stderr");
  std::string target_error, max_average_time;
  run_cmd->add_option("--target-error", target_error,
                      "average until this observable's within-run error is at most the value: R_c=0.005 (R_c/R_s; W, omega0, A, a, "
                      "sigma), as --set protocol.target_error=...");
  run_cmd->add_option("--max-average-time", max_average_time, "with --target-error: the longest averaging, tau (default 10 x average_time)");

  app::PackArgs pack;
  auto* pack_cmd = spec_command(cli, "pack", "settle the shared tall pack of a spec (initial.pack_height) and write it", pack);
  pack_cmd->add_option("--out", pack.out, "the pack file (default: PACKS/<pack id>.h5)");
  pack_cmd->add_option("--packs", pack.packs_dir, "pack cache directory");
  pack_cmd->add_option("--expect-id", pack.expect_id, "fail (exit 2) unless the spec resolves to this pack id (batches)");
  pack_cmd->add_flag("--quiet", pack.quiet, "no progress on stderr");

  app::SpecArgs bottom;
  auto* bottom_cmd = spec_command(cli, "bottom", "the spec's rough bottom measured: grains per d^2, clearance, height spread (JSON)", bottom);

  app::ImportLammpsArgs import_lammps;
  auto* import_cmd = spec_command(cli, "import-lammps", "LAMMPS's chunk averages of a run as DIR/run.h5 (bench/validate-lammps)", import_lammps);
  import_cmd->add_option("--pack", import_lammps.pack, "the pack LAMMPS started from (exported with export-lammps)")->required();
  import_cmd->add_flag("--grid", import_lammps.grid, "print the bins and sampling LAMMPS must use, as shell assignments");
  import_cmd->add_option("--chunks", import_lammps.chunks, "prefix of the fix ave/chunk files (PREFIX.field, .surface, .axial)");
  import_cmd->add_option("--out", import_lammps.out_dir, "run directory to write run.h5 into");
  import_cmd->add_option("--id", import_lammps.id, "the run id to record");

  app::PlanArgs plan;
  auto* plan_cmd = cli.add_subcommand("plan", "expand experiments/ with a preset into RESULTS/plan.mk and manifests");
  plan_cmd->add_option("experiments", plan.experiments, "directory with cell.toml, sweep.toml, fig*.toml")
      ->check(CLI::ExistingDirectory);
  plan_cmd->add_option("--preset", plan.preset, "preset file, or name under EXPERIMENTS/presets/");
  plan_cmd->add_option("--set", plan.overrides, "override a spec key for every run: section.key=value (repeatable)");
  plan_cmd->add_option("--results", plan.results, "output tree (default results/<preset>, results/accuracy[-<study>])");
  auto* study_option = plan_cmd->add_option("--study", plan.study, "an accuracy study spec (experiments/accuracy/<preset>.toml) instead of the figures")
      ->check(CLI::ExistingFile);
  plan_cmd->add_option("--knob", plan.knobs, "with --study: only this knob's rows, its reference included (repeatable)")
      ->needs(study_option);
  plan_cmd->add_option("--reuse", plan.reuse, "another results tree: its finished runs and packs of the same id are linked, not re-run (repeatable)");

  std::string target_plan, target_goal;
  bool target_needed = false;
  auto* target_cmd = cli.add_subcommand("target", "does a study meet a target standard error? RESULTS/plan.json R_c=0.01");
  target_cmd->add_option("plan", target_plan, "RESULTS/plan.json")->required()->check(CLI::ExistingFile);
  target_cmd->add_option("target", target_goal, "NAME=ERROR (R_c, W, omega0, A, a, sigma; lengths in R_s)")->required();
  target_cmd->add_flag("--needed", target_needed, "print only the realisations needed (0: met)");

  std::string accuracy_plan;
  auto* accuracy_cmd = cli.add_subcommand("accuracy", "the accuracy-cost table and plot of a planned accuracy study");
  accuracy_cmd->add_option("plan", accuracy_plan, "RESULTS/plan.json of `plan --study`")->required()->check(CLI::ExistingFile);

  std::string figure_plan;
  auto* figure_cmd = cli.add_subcommand("figure", "gather a figure's runs (RESULTS/<figure>/plan.json -> runs.json)");
  figure_cmd->add_option("plan", figure_plan, "the figure's plan.json")->required()->check(CLI::ExistingFile);

  std::string analyze_file;
  auto* analyze_cmd = cli.add_subcommand("analyze", "a run's figure numbers as JSON: omega_0, R_c, W, a, sigma");
  analyze_cmd->add_option("run", analyze_file, "DIR/run.h5")->required()->check(CLI::ExistingFile);
  std::string analyze_out;
  analyze_cmd->add_option("--out", analyze_out, "write the JSON to this file (atomically) instead of stdout");
  std::string analyze_steady;
  analyze_cmd->add_option("--steady-plot", analyze_steady,
                          "also draw the time series with the steady-state check to this PNG (steady.csv, steady.gp beside it)");

  app::ViewArgs view;
  auto* view_cmd = cli.add_subcommand("view", "the final state as a picture: grains by omega/Omega, the cell cut open at the axis");
  view_cmd->add_option("run", view.run, "a run directory, or its final.h5 / state.h5")->required();
  view_cmd->add_option("--out", view.out, "the PNG (default RUN/view.png)");
  view_cmd->add_option("--width", view.width, "pixels (default 1600)");
  view_cmd->add_option("--height", view.height, "pixels (default 1000)");
  std::string export_in, export_out;
  auto* export_cmd = cli.add_subcommand("export-lammps", "a pack / state.h5 / checkpoint as a LAMMPS data file (atom_style sphere)");
  export_cmd->add_option("state", export_in, "PACK.h5, DIR/state.h5 or DIR/checkpoint.h5")->required()->check(CLI::ExistingFile);
  export_cmd->add_option("--out", export_out, "the data file")->required();

  std::string pool_plan, pool_label;
  auto* pool_cmd = cli.add_subcommand("pool", "pool a fill height's realisations: RESULTS/plan.json LABEL -> RESULTS/ensemble/LABEL.json");
  pool_cmd->add_option("plan", pool_plan, "RESULTS/plan.json")->required()->check(CLI::ExistingFile);
  pool_cmd->add_option("label", pool_label, "the fill height's label in the plan (e.g. H0.400Rs)")->required();

  std::string report_plan;
  auto* report_cmd = cli.add_subcommand("report", "the claims table: RESULTS/summary.json and REPORT.md");
  report_cmd->add_option("plan", report_plan, "RESULTS/plan.json")->required()->check(CLI::ExistingFile);

  std::string regress_results, regress_reference;
  auto* regress_cmd = cli.add_subcommand("regress", "compare a results tree's figures with a committed reference");
  regress_cmd->add_option("results", regress_results, "RESULTS (e.g. results/smoke)")->required()->check(CLI::ExistingDirectory);
  regress_cmd->add_option("reference", regress_reference, "reference directory (figures/reference/smoke)")->required()->check(CLI::ExistingDirectory);
  std::vector<std::string> reference_seeds;
  std::string reference_out;
  auto* reference_cmd = cli.add_subcommand("make-reference", "a figure reference from a preset run with several seeds (first = reference)");
  reference_cmd->add_option("seeds", reference_seeds, "RESULTS of the seeds, the reference seed first")->required()->check(CLI::ExistingDirectory);
  reference_cmd->add_option("--out", reference_out, "reference directory")->required();

  std::string eta_plan;
  int eta_jobs = 1;
  auto* eta_cmd = cli.add_subcommand("eta", "the batch's overall ETA from the measured speed (make prints it after each run)");
  eta_cmd->add_option("plan", eta_plan, "RESULTS/plan.json")->required()->check(CLI::ExistingFile);
  eta_cmd->add_option("--jobs", eta_jobs, "runs side by side")->check(CLI::PositiveNumber);

  app::SummaryArgs summary;
  auto* summary_cmd = cli.add_subcommand("summary", "runs done, reused, failed and missing after a batch");
  summary_cmd->add_option("plan", summary.plan, "RESULTS/plan.json")->required()->check(CLI::ExistingFile);
  summary_cmd->add_option("--since", summary.since, "the batch's start (seconds since the epoch)");
  summary_cmd->add_option("--targets", summary.targets, "all, runs, or figure names (comma separated)");

  app::BenchArgs bench;
  auto* bench_cmd = spec_command(cli, "bench", "measure particle-steps per second of the driven cell", bench);
  bench_cmd->add_option("--steps", bench.steps, "timed steps per repeat")->check(CLI::Range(1L, 1000000000L));
  bench_cmd->add_option("--warmup", bench.warmup, "untimed driven steps first")->check(CLI::Range(0L, 1000000000L));
  bench_cmd->add_option("--repeats", bench.repeats, "repeats (the median is reported)")->check(CLI::Range(1, 1000));
  bench_cmd->add_flag("--quiet", bench.quiet, "no progress on stderr");
  bench_cmd->add_option("--packs", bench.packs_dir, "pack cache for initial.source = \"pack\"");
  bench_cmd->add_option("--record", bench.record, "also write the result JSON to this file (make bench: build/measured-speed.json)");

  app::SpecArgs check;
  auto* check_cmd = spec_command(cli, "check", "validate a spec and print the resolved scene", check);

  auto* keys_cmd = cli.add_subcommand("keys", "list every spec key with its unit and default");
  bool figure_keys = false;
  keys_cmd->add_flag("--figures", figure_keys, "list every figure spec setting ([analysis], [plot], [paper]) with its default instead");
  bool keys_json = false;
  keys_cmd->add_flag("--json", keys_json, "with --figures: as JSON (figure, section, key, default, alternative, doc), for tools and tests");

  app::HardArgs hard;
  auto* hard_cmd = cli.add_subcommand("hard", "run hard cases (experiments/hard/*.toml) and judge their invariants");
  hard_cmd->add_option("cases", hard.cases, "hard-case specs")->check(CLI::ExistingFile);
  hard_cmd->add_flag("--long", hard.long_form, "the long form (long_steps; make hard)");
  hard_cmd->add_option("--out", hard.out_dir, "write <case>.json, HARD.md and hard.json here (reusing unchanged cases)");
  hard_cmd->add_flag("--list", hard.list, "list the scenarios with their parameters and defaults");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  for (int i = 0; i < argc; ++i) run.command_line += (i ? " " : "") + std::string(argv[i]);
  // The target is physics of the run (it sets how long it averages): spec keys, in the run id.
  if (!target_error.empty()) run.overrides.push_back("protocol.target_error=" + target_error);
  if (!max_average_time.empty()) run.overrides.push_back("protocol.max_average_time=" + max_average_time);
  run.domain = pack.domain = bench.domain = mpi.domain();
  if (mpi.active() && mpi.ranks() > 1 && !*run_cmd && !*pack_cmd && !*bench_cmd) {
    if (mpi.rank() == 0)
      std::fprintf(stderr, "error: only run, pack and bench share their work among MPI processes; run '%s' without mpirun\n",
                   cli.get_subcommands().empty() ? "" : cli.get_subcommands().front()->get_name().c_str());
    return static_cast<int>(ExitCode::bad_input);
  }
  // A failure of one process while the others wait in a collective must end the job, with the code.
  // A failure every process meets alike (bad input, an instability the processes agreed on) ends each
  // of them normally, reported once; one that struck some processes only must end the others too.
  auto fail = [&](const char* what, ExitCode code, bool same_everywhere) {
    if (!mpi.active()) std::fprintf(stderr, "error: %s\n", what);
    else if (!same_everywhere) std::fprintf(stderr, "error (process %d of %d): %s\n", mpi.rank(), mpi.ranks(), what);
    else if (mpi.rank() == 0) std::fprintf(stderr, "error: %s\n", what);
    if (mpi.active() && !same_everywhere) {
      std::fflush(stderr);
      mpi.abort(static_cast<int>(code));
    }
    return static_cast<int>(code);
  };

  try {
    if (*run_cmd) return app::run_command(run);
    if (*bench_cmd) return app::bench_command(bench);
    if (*pack_cmd) return app::pack_command(pack);
    if (*plan_cmd) {
      std::error_code ec;  // the makefile must find this binary from anywhere: its absolute path
      const auto self = std::filesystem::canonical("/proc/self/exe", ec);
      plan.shear3d = ec ? std::filesystem::absolute(argv[0]).string() : self.string();
      return plan.study.empty() ? app::plan_command(plan) : app::accuracy_plan_command(plan);
    }
    if (*figure_cmd) return app::figure_command(figure_plan);
    if (*accuracy_cmd) return app::accuracy_command(accuracy_plan);
    if (*target_cmd) return app::target_command(target_plan, target_goal, target_needed);
    if (*summary_cmd) return app::summary_command(summary);
    if (*eta_cmd) return app::eta_command(eta_plan, eta_jobs, argv[0]);
    if (*report_cmd) return app::report_command(report_plan);
    if (*pool_cmd) return app::pool_command(pool_plan, pool_label);
    if (*regress_cmd) return app::regress_command(regress_results, regress_reference);
    if (*reference_cmd) return app::make_reference_command(reference_seeds, reference_out);
    if (*analyze_cmd) return app::analyze_command(analyze_file, analyze_out, analyze_steady);
    if (*view_cmd) return app::view_command(view);
    if (*export_cmd) return app::export_lammps_command(export_in, export_out);
    if (*bottom_cmd) return app::bottom_command(bottom);
    if (*import_cmd) return app::import_lammps_command(import_lammps);
    if (*check_cmd) {
      check.argv0 = argv[0];
      return app::check_command(check);
    }
    if (*hard_cmd) return app::hard_command(hard);
    if (*keys_cmd) {
      if (figure_keys && keys_json) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& [figure, settings] : app::figures::figure_setting_table())
          for (const auto& k : settings)
            out.push_back({{"figure", figure}, {"section", k.section}, {"key", k.key}, {"default", nlohmann::json::parse(k.default_json)},
                           {"alternative", nlohmann::json::parse(k.alternative_json)}, {"doc", k.doc}});
        fmt::print("{}\n", out.dump(1));
      } else {
        fmt::print("{}", figure_keys ? spec::describe_figure_settings(app::figures::figure_setting_table()) : spec::describe_keys());
      }
      return 0;
    }
  } catch (const InputError& e) {
    return fail(e.what(), ExitCode::bad_input, true);  // every process reads the same input
  } catch (const StabilityError& e) {
    return fail(e.what(), ExitCode::unstable, true);  // every process throws it alike (Simulation::run)
  } catch (const std::exception& e) {
    return fail(e.what(), ExitCode::failure, false);
  }
  return static_cast<int>(ExitCode::failure);
}
