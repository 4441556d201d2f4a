// shear3d: split-bottom Couette cell simulations (Cheng et al., PRL 96, 038001 (2006)).
//   shear3d run SPEC --out DIR [--preset FILE ...] [--set key=value ...]   simulate, write DIR/run.h5
//   shear3d bench SPEC [--steps N] [--set ...]          throughput of the driven cell; last line JSON
//   shear3d check SPEC [--set ...]                      validate and print the resolved scene
//   shear3d keys                                        every spec key with unit and default
// Exit codes: 0 ok, 1 failure, 2 bad input (spec, options), 3 the run became unstable.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <cstdio>

#include "apps/commands.hpp"
#include "core/error.hpp"
#include "spec/cell_spec.hpp"

int main(int argc, char** argv) {
  using namespace dem;
  CLI::App cli{"shear3d: granular shear in a split-bottom Couette cell (DEM, reduced units d = m = g = 1)"};
  cli.require_subcommand(1);

  app::RunArgs run;
  auto* run_cmd = cli.add_subcommand("run", "simulate one cell and write DIR/run.h5");
  run_cmd->add_option("spec", run.spec, "cell spec (TOML)")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "output directory")->required();
  run_cmd->add_option("--preset", run.presets, "partial spec merged over SPEC (repeatable, in order)")
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--set", run.overrides, "override a spec key: section.key=value (repeatable)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress on stderr");

  app::BenchArgs bench;
  auto* bench_cmd = cli.add_subcommand("bench", "measure particle-steps per second of the driven cell");
  bench_cmd->add_option("spec", bench.spec, "cell spec (TOML)")->required()->check(CLI::ExistingFile);
  bench_cmd->add_option("--steps", bench.steps, "timed steps per repeat")->check(CLI::Range(1L, 1000000000L));
  bench_cmd->add_option("--warmup", bench.warmup, "untimed driven steps first")->check(CLI::Range(0L, 1000000000L));
  bench_cmd->add_option("--repeats", bench.repeats, "repeats (the median is reported)")->check(CLI::Range(1, 1000));
  bench_cmd->add_option("--preset", bench.presets, "partial spec merged over SPEC (repeatable, in order)")
      ->check(CLI::ExistingFile);
  bench_cmd->add_option("--set", bench.overrides, "override a spec key: section.key=value (repeatable)");
  bench_cmd->add_flag("--quiet", bench.quiet, "no progress on stderr");

  app::SpecArgs check;
  auto* check_cmd = cli.add_subcommand("check", "validate a spec and print the resolved scene");
  check_cmd->add_option("spec", check.spec, "cell spec (TOML)")->required()->check(CLI::ExistingFile);
  check_cmd->add_option("--preset", check.presets, "partial spec merged over SPEC (repeatable, in order)")
      ->check(CLI::ExistingFile);
  check_cmd->add_option("--set", check.overrides, "override a spec key: section.key=value (repeatable)");

  auto* keys_cmd = cli.add_subcommand("keys", "list every spec key with its unit and default");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  for (int i = 0; i < argc; ++i) run.command_line += (i ? " " : "") + std::string(argv[i]);

  try {
    if (*run_cmd) return app::run_command(run);
    if (*bench_cmd) return app::bench_command(bench);
    if (*check_cmd) return app::check_command(check);
    if (*keys_cmd) {
      fmt::print("{}", spec::describe_keys());
      return 0;
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return static_cast<int>(ExitCode::bad_input);
  } catch (const StabilityError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return static_cast<int>(ExitCode::unstable);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return static_cast<int>(ExitCode::failure);
  }
  return static_cast<int>(ExitCode::failure);
}
