// Running gnuplot: the only code that starts it. A script is run with its output paths pointing at temp
// files, which are renamed over the final paths only if gnuplot succeeded (atomic outputs).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dem::io {

struct GnuplotOutput {
  std::string terminal;             // e.g. "pngcairo size 1200,900 font ',22'"
  std::filesystem::path path;       // the final file
};

// Writes `script_body` (which must not set terminal or output) to `script_path` (kept, for users to rerun
// or restyle by hand), then runs it once per output. Throws std::runtime_error naming the script if
// gnuplot fails.
void run_gnuplot(const std::filesystem::path& script_path, const std::string& script_body,
                 const std::vector<GnuplotOutput>& outputs);

}  // namespace dem::io
