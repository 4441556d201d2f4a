// Fuzzed inputs through the built shear3d binary (issue 15, item 4): mutated spec files (`check` and
// `run`), mutated --set values, and mutated checkpoints (as a run's initial.file, and to export-lammps),
// each one that the in-process reader refuses. The binary must exit with 2 (bad input), name the file in
// its message, and leave no output file behind.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/fuzz_cases.hpp"
#include "fuzz/mutator.hpp"
#include "io/checkpoint.hpp"
#include "scene/cell_run.hpp"
#include "spec/cell_spec.hpp"

extern char** environ;

namespace dem::fuzz {
namespace {

// Runs the binary with `args` (no shell: any bytes but NUL pass as they are); stderr to `err`. Exit code.
int run_shear3d(const std::vector<std::string>& args, const fs::path& err) {
  std::vector<std::string> all = {SHEAR3D_BIN};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&io, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (rc != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The files under `dir` (none if it does not exist).
std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().string());
  return out;
}

void expect_refused(int code, const fs::path& err, const std::string& name, const fs::path& out_dir, const std::string& what) {
  SCOPED_TRACE(what);
  const std::string message = slurp(err);
  trace(what + " -> exit " + std::to_string(code) + ": " + message);
  EXPECT_EQ(code, 2) << message;
  EXPECT_NE(message.find(name), std::string::npos) << "the message does not name " << name << ":\n" << message;
  EXPECT_EQ(files_in(out_dir), std::vector<std::string>{}) << message;
}

TEST(FuzzCli, MutatedSpecsAndOverridesExitWithBadInput) {
  ScratchDir scratch("cli_spec");
  const fs::path cell = experiments_dir() / "cell.toml";
  const std::string cell_text = slurp(cell);
  Mutator m(kSeed + 8);
  int specs = 0, overrides = 0;
  for (int i = 0; i < 2000 && specs < 30; ++i) {
    const fs::path spec = scratch.path() / ("spec" + std::to_string(specs) + ".toml");
    const std::string text = m.text(cell_text);
    try {
      (void)spec::parse_cell_spec(text, spec.string());
      continue;  // accepted: not a case for this test
    } catch (const InputError&) {
    }
    spit(spec, text);
    const fs::path out = scratch.path() / ("out" + std::to_string(specs));
    const fs::path err = scratch.path() / "err.txt";
    const int code = specs % 2 == 0 ? run_shear3d({"check", spec.string()}, err)
                                    : run_shear3d({"run", spec.string(), "--out", out.string(), "--quiet"}, err);
    expect_refused(code, err, spec.filename().string(), out, "spec " + std::to_string(specs) + ": " + m.describe());
    ++specs;
  }
  EXPECT_EQ(specs, 30);
  const std::vector<std::string> seeds = {"geometry.fill_height=0.8R_s", "contact.k_n=2e4", "run.seed=7",
                                          "protocol.blocks=4", "initial.source=pack", "integration.dt=5e-4"};
  for (int i = 0; i < 2000 && overrides < 10; ++i) {
    const std::string o = m.text(seeds[static_cast<std::size_t>(i) % seeds.size()]);
    if (o.find('\0') != std::string::npos) continue;
    try {
      (void)spec::parse_cell_spec(cell_text, cell.string(), {o});
      continue;
    } catch (const InputError&) {
    }
    const fs::path out = scratch.path() / ("set" + std::to_string(overrides));
    const fs::path err = scratch.path() / "err.txt";
    const int code = run_shear3d({"run", cell.string(), "--out", out.string(), "--quiet", "--set", o}, err);
    // A bad override is named by its text; a cross-key check it fails may point at the spec instead.
    const std::string message = slurp(err);
    const std::string name = message.find("--set '") != std::string::npos ? "--set '" : cell.filename().string();
    expect_refused(code, err, name, out, "--set '" + o + "'");
    ++overrides;
  }
  EXPECT_EQ(overrides, 10);
}

TEST(FuzzCli, MutatedCheckpointsExitWithBadInput) {
  ScratchDir scratch("cli_checkpoint");
  scene::CellConfig c;
  c.split_radius = 3.0;
  c.outer_radius = 1.3018 * 3.0;
  c.fill_height = 2.0;
  c.dt = 5.0e-4;
  c.settle_ke_threshold = 1.0e-2;
  c.transient_time = 0.05;
  c.average_time = 0.1;
  c.sample_interval = 0.01;
  c.blocks = 2;
  const scene::CellRunResult r = scene::run_cell(c);
  const fs::path seed = scratch.path() / "state.h5";
  io::write_cell_checkpoint(seed, {"final", r.final_state, r.packing, r.settle, 0, 0, {}, {}, 0}, "seed");
  const std::string bytes = slurp(seed);
  const std::vector<std::string> spec_args = {
      "--quiet", "--set", "geometry.split_radius=4", "--set", "geometry.fill_height=2.0", "--set", "integration.dt=5e-4",
      "--set", "initial.source=state"};
  Mutator m(kSeed + 9);
  int cases = 0;
  for (int i = 0; i < 2000 && cases < 12; ++i) {
    const fs::path file = scratch.path() / ("mutated" + std::to_string(cases) + ".h5");
    spit(file, m.bytes(bytes));
    try {
      (void)io::read_cell_checkpoint(file);
      continue;  // accepted: not a case for this test
    } catch (const InputError&) {
    } catch (const std::exception& e) {
      ADD_FAILURE() << "the reader threw something other than an InputError: " << e.what();
    }
    const fs::path out = scratch.path() / ("out" + std::to_string(cases));
    const fs::path err = scratch.path() / "err.txt";
    int code = 0;
    if (cases % 2 == 0) {
      std::vector<std::string> args = {"run", (experiments_dir() / "cell.toml").string(), "--out", out.string()};
      args.insert(args.end(), spec_args.begin(), spec_args.end());
      args.insert(args.end(), {"--set", "initial.file=" + file.string()});
      code = run_shear3d(args, err);
    } else {
      code = run_shear3d({"export-lammps", file.string(), "--out", (out / "pack.data").string()}, err);
    }
    expect_refused(code, err, file.filename().string(), out, "checkpoint " + std::to_string(cases) + ": " + m.describe());
    ++cases;
  }
  EXPECT_EQ(cases, 12);
}

}  // namespace
}  // namespace dem::fuzz
