// steady.png: a run's time series (run.h5 /observables) against the time since the disk started, the
// discarded transient shaded, with the steady-state check's fitted trends of omega_0 and the disk torque
// over the averaging window (analysis/steady_state.hpp). Beside it steady.csv (the series),
// steady.blocks.csv (the check's block means) and steady.gp.
#pragma once

#include <filesystem>
#include <string>

#include "analysis/steady_state.hpp"
#include "io/run_file_data.hpp"

namespace dem::steady {

struct SteadyPlotInput {
  const io::RunFileData* run = nullptr;
  double omega = 0.0, split_radius = 0.0, fill_height = 0.0;  // the disk's Omega, R_s, H (from the config)
  analysis::SteadyVerdict verdict;
  std::string source;  // the run file, for the caption
};

// A run without a series gets a picture that says so. Throws std::runtime_error if gnuplot fails.
void draw_steady_plot(const SteadyPlotInput& in, const std::filesystem::path& png);

}  // namespace dem::steady
