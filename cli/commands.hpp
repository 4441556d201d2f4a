// The shear3d subcommands. Each returns the process exit code (core/error.hpp: ExitCode).
#pragma once

#include <string>
#include <vector>

namespace dem {
class Domain;
}

namespace dem::app {

struct SpecArgs {
  std::string spec;
  std::vector<std::string> presets;    // --preset FILE: partial specs merged over the spec, in order
  std::vector<std::string> overrides;  // --set key=value, applied last
  std::string argv0;                   // the binary (check and plan find the measured speed beside it)
  // Under an MPI launcher: the processes the run is shared among. Every process runs the command; the
  // first writes the files and prints.
  Domain* domain = nullptr;
  bool writes() const;
};

struct RunArgs : SpecArgs {
  std::string out_dir;
  std::string packs_dir;  // cache of shared packs (initial.source = "pack"); default <out>/../packs
  std::string label;      // prefix of progress lines (e.g. "H=0.40R_s"), for batches
  std::string expect_id;  // if set: the run id the spec must resolve to (a batch's plan named the run by it)
  bool quiet = false;
  std::string command_line;
};

struct PackArgs : SpecArgs {
  std::string out;        // the pack file; default <packs>/<pack id>.h5
  std::string packs_dir = "results/packs";
  std::string expect_id;
  bool quiet = false;
};

struct BenchArgs : SpecArgs {
  long steps = 20000;
  long warmup = 2000;
  int repeats = 3;
  bool quiet = false;
  std::string record;  // write the result JSON here too (the measured speed `check` and `plan` use)
  std::string packs_dir = "results/packs";  // initial.source = "pack": the pack cache
};

int run_command(const RunArgs& args);
int bench_command(const BenchArgs& args);
int check_command(const SpecArgs& args);
int bottom_command(const SpecArgs& args);
struct ImportLammpsArgs : SpecArgs {
  std::string pack, chunks, out_dir, id;
  bool grid = false;
};
int import_lammps_command(const ImportLammpsArgs& args);  // LAMMPS's fix ave/chunk output as a run  // the rough bottom and its roughness, as JSON
int pack_command(const PackArgs& args);
struct HardArgs {
  std::vector<std::string> cases;  // experiments/hard/<case>.toml
  bool long_form = false;          // the cases' long_steps (make hard) instead of steps (ctest -L hard)
  std::string out_dir;             // per-case JSON (reused if unchanged), HARD.md, hard.json; "" none
  bool list = false;               // list the scenarios and their parameters instead
};
int hard_command(const HardArgs& args);  // exit 0 if every case passed, 1 if one failed
// A run's figure numbers as JSON, to stdout or (atomically) to out_file.
int analyze_command(const std::string& run_file, const std::string& out_file = "", const std::string& steady_plot = "");
// A pack, a run's state.h5 or a checkpoint as a LAMMPS data file (atom_style sphere).
int export_lammps_command(const std::string& state_file, const std::string& out);

}  // namespace dem::app
