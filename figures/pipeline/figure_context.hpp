// What every figure builder gets: the figure's plan, its fill heights loaded (each one's pooled ensemble
// of realisations, RESULTS/ensemble/<label>.json, and realisation 0's run file for its bins, parameters
// and final state), where its outputs go, and its provenance (preset, run ids, code revision).
#pragma once

#include "plot/gnuplot_variables.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "io/run_file_data.hpp"
#include "plot/table.hpp"

namespace dem::app::figures {

using plot::GnuplotVariables;

// One fill height of the figure.
struct FigureRun {
  double H = 0.0, H_over_Rs = 0.0;  // d, and in R_s
  std::string label;                // its ensemble's name (H0.400Rs)
  std::string id;                   // realisation 0's run id
  std::vector<std::string> ids;     // every realisation's
  io::RunFileData data;             // realisation 0's run file: bins, parameters; its state.h5 beside it
  nlohmann::json ensemble;          // RESULTS/ensemble/<label>.json (shear3d pool)
  double omega = 0.0;               // Omega of the runs
};

// A pooled number: the mean over realisations, its standard error (their spread / sqrt(n), the error
// bars), n, and the mean within-run error (NaN where absent).
struct Pooled {
  double mean = 0.0, sem = 0.0, within = 0.0;
  double n = 0.0;
};
// A pooled profile or field of omega/Omega, bin by bin.
struct PooledBins {
  std::vector<double> x, mean, sem, within, n;
};

struct FigureContext {
  nlohmann::json plan;                  // RESULTS/<figure>/plan.json
  std::string name;                     // fig1 ...
  std::filesystem::path results;        // RESULTS: fig1.png, fig1.pdf, fig1*.csv go here
  std::filesystem::path work;           // RESULTS/<figure>/: gnuplot scripts and logs
  double split_radius = 0.0;
  std::vector<FigureRun> runs;          // the fill heights, ascending H
  int realisations = 1;                 // planned per height
  std::vector<std::string> provenance;  // "preset ...", "runs ...", "code revision ..."
  // The figure's settings, every key its unit declares resolved (the spec's value or the default):
  // RESULTS/<figure>/plan.json "analysis", "plot", "paper".
  nlohmann::json analysis, plot, paper;
  std::string preset;
};

// A setting of the figure ("plot", "log_y"); throws if the plan lacks it (a key the unit never declared).
const nlohmann::json& setting(const FigureContext& ctx, const std::string& section, const std::string& key);
double number_setting(const FigureContext& ctx, const std::string& section, const std::string& key);
bool flag_setting(const FigureContext& ctx, const std::string& section, const std::string& key);
std::string text_setting(const FigureContext& ctx, const std::string& section, const std::string& key);

// The x range of a figure against H/R_s: 1.2 (the paper's), or past the tallest fill height (in tenths).
double height_axis_max(const FigureContext& ctx);

// The x axis of a figure against H (its plot.x: "H_m/R_s" or "H/R_s"): x_max, xcol, xerr, x_label.
void height_axis_variables(const FigureContext& ctx, GnuplotVariables& v);

// The line every figure carries under its plots: the cell size against the paper's, the preset, the
// realisations and what the error bars are.
std::string caption_line(const FigureContext& ctx, const std::string& extra = "");


FigureContext load_figure(const std::filesystem::path& figure_plan);

// Writes RESULTS/<file>.csv with the provenance as header lines; returns its path.
std::filesystem::path write_table(const FigureContext& ctx, const std::string& file, plot::Table table);
// Runs the figure's gnuplot script (figures/<figure>/<figure>.gp, after figures/plot/style.gp, with
// `vars` defined first) into RESULTS/<figure>.png and .pdf, keeps the whole script as
// RESULTS/<figure>/<figure>.gp, and stamps the PNG and PDF with the provenance.
void render(const FigureContext& ctx, const GnuplotVariables& vars, const std::string& title, int width_px = 1400,
            int height_px = 1000);

// A pooled number of the ensemble (pool_command.cpp: numbers.<quantity>), NaN where no realisation has it.
Pooled pooled(const FigureRun& run, const std::string& quantity);
// profiles.surface / profiles.axial, or the field ([h][r] row-major, x empty).
PooledBins pooled_bins(const FigureRun& run, const std::string& which);
// CSV columns of a pooled number: <name>, <name>_sem, <name>_n, <name>_within, and a row's four values.
void add_pooled_columns(plot::Table& table, const std::string& name);
// The first columns of a table against H: H_over_Rs (the fill height asked, the cut of the pack), then
// H_measured_over_Rs pooled (columns 2-5: the free surface H_m measured in every run, analyze_command.cpp).
void add_height_columns(plot::Table& table);
std::vector<double> height_row(const FigureRun& run);
void push_pooled(std::vector<double>& row, const Pooled& p);
}  // namespace dem::app::figures
