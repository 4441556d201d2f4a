// The shear3d subcommands. Each returns the process exit code (core/error.hpp: ExitCode).
#pragma once

#include <string>
#include <vector>

namespace dem::app {

struct SpecArgs {
  std::string spec;
  std::vector<std::string> presets;    // --preset FILE: partial specs merged over the spec, in order
  std::vector<std::string> overrides;  // --set key=value, applied last
};

struct RunArgs : SpecArgs {
  std::string out_dir;
  bool quiet = false;
  std::string command_line;
};

struct BenchArgs : SpecArgs {
  long steps = 20000;
  long warmup = 2000;
  int repeats = 3;
  bool quiet = false;
};

int run_command(const RunArgs& args);
int bench_command(const BenchArgs& args);
int check_command(const SpecArgs& args);

}  // namespace dem::app
