// Figure specs (experiments/figN.toml): which runs of the study a figure needs, and the analysis and
// plot settings its tools read. Only the run selection shapes the batch; analysis and plot settings
// never change a run's identity, so restyling a figure re-renders it without re-simulating.
//
//   [figure]   title = "..."                        (required)
//   [runs]     fill_heights = "sweep"               every H of the study's sweep (optionally filtered by
//              min_height / max_height, d or "xR_s"), or
//              fill_heights = ["0.4R_s", "0.88R_s"] for each, the sweep's nearest H
//   [analysis] [plot] [paper]   the figure's settings: each key is declared by the figure's drawing
//              code (figures/figN/figN_keys.cpp: name, kind, default, bounds, what it does), checked here
//              (unknown key, wrong kind, out of bounds: SpecError "file:line:col: ...") and carried, every
//              declared key resolved with its default, as JSON to the figure (RESULTS/<figure>/plan.json).
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace dem::spec {

// One setting a figure reads. The figure code declares it; the spec library only checks it.
enum class SettingKind { number, flag, text, numbers, texts, number_lists };
struct FigureSetting {
  std::string section;            // "analysis", "plot" or "paper"
  std::string key;
  SettingKind kind = SettingKind::number;
  std::string default_json;       // the default, as JSON text ("0.6", "true", "[\"white\"]")
  std::string alternative_json;   // another valid value, as JSON text: tests set it and see the output change
  std::string doc;                // what it does, with units
  double min = -std::numeric_limits<double>::infinity();  // numbers: bounds of each element (inclusive)
  double max = std::numeric_limits<double>::infinity();
  std::size_t length = 0;         // lists: the exact length (0: any, but not empty)
  bool ascending = false;         // numbers: strictly ascending
  std::vector<std::string> choices;  // text(s): the allowed values (empty: any); "#rrggbb" also admits hex colours
};
// The figures that have drawing code, each with its settings.
using FigureSettingTable = std::vector<std::pair<std::string, std::vector<FigureSetting>>>;

struct FigureSpec {
  std::string name;    // the file's stem, e.g. "fig3"
  std::string source;  // the file
  std::string title;
  bool whole_sweep = true;           // fill_heights = "sweep"
  std::vector<double> heights;       // else the requested H, d
  double min_height = 0.0;           // whole_sweep: filter, d
  double max_height = std::numeric_limits<double>::infinity();
  std::string analysis_json = "{}";  // [analysis] as JSON, every declared key (defaults filled in)
  std::string plot_json = "{}";      // [plot] as JSON, likewise
  std::string paper_json = "{}";     // [paper] (the paper's reference values) as JSON, likewise
};

// Errors are SpecError "file:line:col: message". `split_radius` resolves "xR_s" lengths. `settings`: the
// figures with drawing code and what each reads; a figure not in it (gathered only) may have no
// [analysis], [plot] or [paper] key.
FigureSpec parse_figure_spec(const std::string& text, const std::string& name, double split_radius,
                             const FigureSettingTable& settings);
FigureSpec load_figure_spec(const std::string& path, double split_radius, const FigureSettingTable& settings);

// `shear3d keys --figures`: every figure's settings, one per line ("fig1 plot.H_star_line = 0.6  # doc").
std::string describe_figure_settings(const FigureSettingTable& settings);

// The sweep heights a figure uses (indices into `sweep`, ascending H, no repeats) and, per requested
// height, the index picked (the nearest; ties go to the lower H).
struct FigurePick {
  std::vector<std::size_t> runs;
  std::vector<std::pair<double, std::size_t>> requested;  // (requested H, index)
};
FigurePick pick_runs(const FigureSpec& figure, const std::vector<double>& sweep);

}  // namespace dem::spec
