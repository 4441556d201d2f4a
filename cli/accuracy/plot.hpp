// accuracy.png/.pdf: per observable |deviation from the knob's reference| against CPU time (log-log), one
// symbol per knob, the Pareto front, the stated tolerance and the presets at their estimated cost
// (gnuplot; the points in accuracy.dat, the script in accuracy.gp).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

#include "cli/accuracy/results.hpp"

namespace dem::app::accuracy {

// Writes R/accuracy.dat, R/accuracy.gp, R/accuracy.png and R/accuracy.pdf.
void write_plot(const nlohmann::json& plan, const Results& res, const std::filesystem::path& R);

}  // namespace dem::app::accuracy
