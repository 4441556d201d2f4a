// Fuzzed figure specs (issue 15, item 4): experiments/fig1.toml ... fig5.toml, read as a study reads them
// (R_s of experiments/cell.toml). Every case is refused with a SpecError located "file:line:col", or
// accepted and valid: finite heights > 0, [analysis] and [plot] as JSON that parses
// (the figure tools read them back), and a pick from the sweep's heights.
#include <gtest/gtest.h>

#include "pipeline/registry.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/fuzz_cases.hpp"
#include "fuzz/mutator.hpp"
#include "spec/cell_spec.hpp"
#include "spec/figure_spec.hpp"

namespace dem::fuzz {
namespace {

const std::vector<std::string> kFigureLines = {
    "[figure]", "[runs]", "[analysis]", "[plot]", "[figures]", "[[runs]]", "title = \"t\"", "title = 1",
    "fill_heights = \"sweep\"", "fill_heights = \"all\"", "fill_heights = []", "fill_heights = [\"0.4R_s\"]",
    "min_height = \"0.5R_s\"", "max_height = 0.1", "min_height = -1", "log_y = true", "bands = [nan, inf]",
    "x = 1979-05-27T07:32:00Z", "y = { a = [1, { b = 2 }] }", "z = 1e308", "[paper]", "colours = [\"white\"]",
    "colours = [\"#12345g\", \"a\", \"b\", \"c\", \"d\", \"e\"]", "H_star_line = 2.5", "x = \"H\"", "h_over_H = [[0.5, 2]]",
    "h_over_H = [[]]", "sigma = -1", "contours = 1", "min_grains = \"1\"", "collapse_x_max = 1e400"};

TEST(FuzzFigureSpec, MutatedFigureSpecsAreRefusedLocatedOrValid) {
  const fs::path exp = experiments_dir();
  const spec::ResolvedSpec study = spec::load_cell_spec((exp / "cell.toml").string(), {}, {(exp / "sweep.toml").string()});
  const double rs = study.config.split_radius;
  std::vector<std::pair<std::string, std::string>> seeds;
  for (int k = 1; k <= 5; ++k) {
    const fs::path p = exp / ("fig" + std::to_string(k) + ".toml");
    seeds.push_back({p.string(), slurp(p)});
    ASSERT_NO_THROW(spec::parse_figure_spec(seeds.back().second, seeds.back().first, rs, app::figures::figure_setting_table()));
  }
  const spec::FigureSettingTable settings = app::figures::figure_setting_table();
  Mutator m(kSeed + 3, kFigureLines);
  Tally tally("figure spec (experiments/fig1-5.toml)");
  const int n = case_count(4000);
  for (int i = 0; i < n; ++i) {
    const auto& [name, seed] = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const std::string text = m.text(seed);
    const std::string mutation = "case " + std::to_string(i) + ", " + name + ": " + m.describe();
    try {
      const spec::FigureSpec f = spec::parse_figure_spec(text, name, rs, settings);
      bool ok = true;
      for (const double h : f.heights) ok = ok && std::isfinite(h) && h > 0.0;
      ok = ok && f.min_height >= 0.0 && f.min_height <= f.max_height && !std::isnan(f.max_height);
      // the settings reach the figure as valid JSON objects
      for (const std::string* j : {&f.analysis_json, &f.plot_json, &f.paper_json})
        ok = ok && nlohmann::json::accept(*j) && nlohmann::json::parse(*j).is_object();
      if (!ok) {
        tally.bug("accepted heights that are not finite and > 0, or min_height > max_height", mutation, text);
        continue;
      }
      try {
        const auto analysis = nlohmann::json::parse(f.analysis_json), plot = nlohmann::json::parse(f.plot_json);
        if (!analysis.is_object() || !plot.is_object()) throw std::runtime_error("not a JSON object");
      } catch (const std::exception& e) {
        tally.bug(std::string("[analysis] or [plot] is not valid JSON: ") + e.what() + "\n" + f.analysis_json + "\n" + f.plot_json,
                  mutation, text);
        continue;
      }
      const spec::FigurePick pick = spec::pick_runs(f, study.sweep_heights);
      for (const std::size_t r : pick.runs)
        if (r >= study.sweep_heights.size()) {
          ok = false;
          break;
        }
      if (!ok) tally.bug("picked a run outside the sweep", mutation, text);
      else tally.accepted();
    } catch (const InputError& e) {
      if (located_line_col(e.what(), name, line_count(text))) tally.refused();
      else tally.bug(std::string("refused without a location: ") + e.what(), mutation, text);
    } catch (const std::exception& e) {
      tally.bug(std::string("threw something other than an InputError: ") + e.what(), mutation, text);
    } catch (...) {
      tally.bug("threw a non-std exception", mutation, text);
    }
  }
  EXPECT_EQ(tally.bugs(), 0);
}

}  // namespace
}  // namespace dem::fuzz
