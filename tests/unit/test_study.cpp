// Figure specs and the study: which runs a figure picks from the sweep, that analysis and plot settings
// never touch a run's identity, and that the layers (sweep, preset, --set) merge as documented.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include "spec/cell_spec.hpp"
#include "spec/figure_spec.hpp"
#include "spec/study.hpp"

namespace dem {
namespace {

using spec::FigureSetting;
using spec::SettingKind;
using spec::SpecError;

// A made-up figure's settings, one of each kind (the real ones are the figures' own: figures/figN/).
FigureSetting spec_setting(std::string section, std::string key, SettingKind kind, std::string def, std::string alt, std::string doc) {
  FigureSetting f;
  f.section = std::move(section), f.key = std::move(key), f.kind = kind;
  f.default_json = std::move(def), f.alternative_json = std::move(alt), f.doc = std::move(doc);
  return f;
}

spec::FigureSettingTable test_settings() {
  std::vector<FigureSetting> s;
  s.push_back(spec_setting("plot", "log_y", SettingKind::flag, "true", "false", "log axis"));
  s.push_back(spec_setting("plot", "line", SettingKind::number, "0.6", "0.7", "R_s"));
  s.back().min = 0.0, s.back().max = 2.0;
  s.push_back(spec_setting("plot", "colours", SettingKind::texts, "[\"white\", \"blue\"]", "[\"blue\", \"white\"]", "two colours"));
  s.back().length = 2, s.back().choices = {"white", "blue", "#rrggbb"};
  s.push_back(spec_setting("plot", "x", SettingKind::text, "\"H\"", "\"H_m\"", "axis"));
  s.back().choices = {"H", "H_m"};
  s.push_back(spec_setting("analysis", "bands", SettingKind::numbers, "[0, 0.5, 1]", "[0, 0.2, 1]", "edges"));
  s.back().length = 3, s.back().ascending = true, s.back().min = 0.0, s.back().max = 1.0;
  s.push_back(spec_setting("analysis", "h_over_H", SettingKind::number_lists, "[[0.5]]", "[[0.2, 0.4]]", "per panel"));
  s.back().min = 0.0, s.back().max = 1.0;
  s.push_back(spec_setting("paper", "sigma", SettingKind::number, "0.18", "0.2", "R_s"));
  // fig1's, as the study tests' specs use them
  std::vector<FigureSetting> fig1;
  fig1.push_back(spec_setting("plot", "x", SettingKind::text, "\"H_m/R_s\"", "\"H/R_s\"", "axis"));
  fig1.back().choices = {"H_m/R_s", "H/R_s"};
  fig1.push_back(spec_setting("plot", "inset_H", SettingKind::number, "0.4", "0.8", "R_s"));
  return {{"fig1", fig1}, {"fig2", s}, {"fig9", s}};
}

spec::FigureSpec parse_figure_spec(const std::string& text, const std::string& name, double rs) {
  return spec::parse_figure_spec(text, name, rs, test_settings());
}

std::string error_of(const std::string& text) {
  try {
    parse_figure_spec(text, "experiments/fig9.toml", 10.0);
  } catch (const SpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

const std::string kTitle = "[figure]\ntitle = \"t\"\n";

TEST(FigureSpec, ReadsTheRunSelectionAndCarriesAnalysisAndPlotAsJson) {
  const auto f = parse_figure_spec(kTitle + "[runs]\nfill_heights = [\"0.4R_s\", 8.8]\n[analysis]\nbands = [0.0, 0.5, 1]\n"
                                   "[plot]\nlog_y = true\n", "experiments/fig2.toml", 10.0);
  EXPECT_EQ(f.name, "fig2");
  EXPECT_FALSE(f.whole_sweep);
  EXPECT_EQ(f.heights, (std::vector<double>{4.0, 8.8}));
  EXPECT_EQ(f.analysis_json, "{\"bands\": [0, 0.5, 1], \"h_over_H\": [[0.5]]}");
  EXPECT_EQ(f.plot_json, "{\"log_y\": true, \"line\": 0.6, \"colours\": [\"white\", \"blue\"], \"x\": \"H\"}");
  const auto s = parse_figure_spec(kTitle + "[runs]\nfill_heights = \"sweep\"\nmin_height = \"0.5R_s\"\n", "fig5.toml", 10.0);
  EXPECT_TRUE(s.whole_sweep);
  EXPECT_EQ(s.min_height, 5.0);
  EXPECT_EQ(s.max_height, std::numeric_limits<double>::infinity());
}

TEST(FigureSpec, EveryErrorIsLocated) {
  EXPECT_TRUE(starts_with(error_of("[figur]\ntitle = \"t\"\n"), "experiments/fig9.toml:1:2: unknown section [figur] (did you mean 'figure'?)"));
  EXPECT_TRUE(starts_with(error_of("[runs]\nfill_heights = \"sweep\"\n"), "experiments/fig9.toml:1:1: a figure spec needs [figure] title"));
  EXPECT_TRUE(starts_with(error_of(kTitle), "experiments/fig9.toml:1:1: a figure spec needs [runs] fill_heights"));
  EXPECT_TRUE(starts_with(error_of(kTitle + "[runs]\nfill_heights = \"all\"\n"), "experiments/fig9.toml:4:16: runs.fill_heights"));
  EXPECT_TRUE(starts_with(error_of(kTitle + "[runs]\nfill_heights = []\n"), "experiments/fig9.toml:4:16: "));
  EXPECT_TRUE(starts_with(error_of(kTitle + "[runs]\nfill_heights = [\"0.4R_s\", \"x\"]\n"), "experiments/fig9.toml:4:27: runs.fill_heights: expected a height"));
  EXPECT_TRUE(starts_with(error_of(kTitle + "[runs]\nfill_heights = \"sweep\"\nmin_heigth = 3\n"),
                          "experiments/fig9.toml:5:1: unknown key 'min_heigth' in [runs] (did you mean 'min_height'?)"));
  EXPECT_TRUE(starts_with(error_of(kTitle + "[runs]\nfill_heights = [4.0]\nmin_height = 3\n"),
                          "experiments/fig9.toml:5:14: runs.min_height filters the sweep"));
  EXPECT_TRUE(starts_with(error_of(kTitle + "[runs\n"), "experiments/fig9.toml:3:"));
  EXPECT_TRUE(starts_with(error_of("[figure]\ntitle = \"t\"\ncolour = 1\n[runs]\nfill_heights = \"sweep\"\n"),
                          "experiments/fig9.toml:3:1: unknown key 'colour' in [figure]"));
}

// Every setting is checked against its declaration, with the value's location; a figure with no drawing
// code reads no settings, so it may have none.
TEST(FigureSpec, SettingsAreCheckedLocatedAndResolvedWithDefaults) {
  const std::string runs = "[runs]\nfill_heights = \"sweep\"\n";
  const auto with = [&](const std::string& body) { return kTitle + runs + body; };
  EXPECT_TRUE(starts_with(error_of(with("[plot]\nlog_x = true\n")), "experiments/fig9.toml:6:1: unknown key 'log_x' in [plot] (did you mean 'log_y'?)"));
  EXPECT_TRUE(starts_with(error_of(with("[plot]\nlog_y = 1\n")), "experiments/fig9.toml:6:9: plot.log_y: expected true or false"));
  EXPECT_TRUE(starts_with(error_of(with("[plot]\nline = 3\n")), "experiments/fig9.toml:6:8: plot.line: 3 is outside [0, 2]"));
  EXPECT_TRUE(starts_with(error_of(with("[plot]\nline = \"0.6\"\n")), "experiments/fig9.toml:6:8: plot.line: expected a finite number"));
  EXPECT_TRUE(starts_with(error_of(with("[plot]\ncolours = [\"white\"]\n")), "experiments/fig9.toml:6:11: plot.colours: expected 2 values, got 1"));
  EXPECT_EQ(error_of(with("[plot]\ncolours = [\"white\", \"bleu\"]\n")),
            "experiments/fig9.toml:6:21: plot.colours: \"bleu\" is not one of \"white\", \"blue\", \"#rrggbb\" (did you mean 'blue'?)");
  EXPECT_TRUE(starts_with(error_of(with("[plot]\nx = \"h\"\n")), "experiments/fig9.toml:6:5: plot.x: \"h\" is not one of"));
  EXPECT_TRUE(starts_with(error_of(with("[analysis]\nbands = [0, 1, 0.5]\n")), "experiments/fig9.toml:6:16: analysis.bands: the values must be strictly ascending"));
  EXPECT_TRUE(starts_with(error_of(with("[analysis]\nh_over_H = [0.5]\n")), "experiments/fig9.toml:6:13: analysis.h_over_H: expected a list of numbers in each place"));
  EXPECT_TRUE(starts_with(error_of(with("[analysis]\nh_over_H = [[0.5, 1.5]]\n")), "experiments/fig9.toml:6:19: analysis.h_over_H: 1.5 is outside [0, 1]"));
  EXPECT_TRUE(starts_with(error_of(with("[paper]\nsigma = inf\n")), "experiments/fig9.toml:6:9: paper.sigma: expected a finite number"));
  // a hex colour where the choices admit one; defaults fill what the spec leaves out
  const auto f = parse_figure_spec(with("[plot]\ncolours = [\"#00ff7F\", \"blue\"]\nline = 1\n[paper]\nsigma = 0.2\n"), "fig9.toml", 10.0);
  EXPECT_EQ(f.plot_json, "{\"log_y\": true, \"line\": 1, \"colours\": [\"#00ff7F\", \"blue\"], \"x\": \"H\"}");
  EXPECT_EQ(f.paper_json, "{\"sigma\": 0.2}");
  // a figure without drawing code (not in the table)
  EXPECT_EQ(spec::parse_figure_spec(with(""), "fig7.toml", 10.0, test_settings()).plot_json, "{}");
  try {
    spec::parse_figure_spec(with("[plot]\nlog_y = true\n"), "fig7.toml", 10.0, test_settings());
    ADD_FAILURE() << "fig7 has no drawing code: its [plot] key must be refused";
  } catch (const SpecError& e) {
    EXPECT_TRUE(starts_with(e.what(), "fig7.toml:6:1: unknown key 'log_y' in [plot] (fig7 reads no [plot] settings)")) << e.what();
  }
}

TEST(FigureSpec, PicksTheNearestHeightOfTheSweepForEachRequestedOne) {
  const std::vector<double> sweep = {2.0, 4.0, 6.5, 9.0, 11.0};
  spec::FigureSpec f;
  f.whole_sweep = false;
  f.heights = {8.75, 4.0, 7.75, 5.0};  // 7.75 is 1.25 from both 6.5 and 9.0 (exactly): the tie goes to the lower H
  const auto p = spec::pick_runs(f, sweep);
  EXPECT_EQ(p.runs, (std::vector<std::size_t>{1, 2, 3}));  // ascending H, each once
  ASSERT_EQ(p.requested.size(), 4u);
  EXPECT_EQ(p.requested[0].second, 3u);
  EXPECT_EQ(p.requested[1].second, 1u);
  EXPECT_EQ(p.requested[2].second, 2u);
  EXPECT_EQ(p.requested[3].second, 1u);
  spec::FigureSpec all;
  all.min_height = 4.0;
  all.max_height = 9.0;
  EXPECT_EQ(spec::pick_runs(all, sweep).runs, (std::vector<std::size_t>{1, 2, 3}));  // bounds included
}

class StudyTest : public ::testing::Test {
 protected:
  // One directory per test: ctest runs the cases of this file side by side.
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                              (std::string("study_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    write("cell.toml", "[geometry]\nsplit_radius = 10.0\nfill_height = \"0.4R_s\"\n[protocol]\naverage_time = 50.0\n");
    write("sweep.toml", "[sweep]\nfill_heights = [\"0.2R_s\", \"0.4R_s\", \"0.9R_s\"]\n[initial]\nsource = \"pack\"\n");
    write("small.toml", "[geometry]\nsplit_radius = 5.0\n[sweep]\nfill_heights = [\"0.4R_s\", \"1.0R_s\"]\n");
    write("fig1.toml", kTitle + "[runs]\nfill_heights = \"sweep\"\n[plot]\nx = \"H_m/R_s\"\n");
    write("fig2.toml", kTitle + "[runs]\nfill_heights = [\"0.4R_s\", \"0.88R_s\"]\n");
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
  spec::StudyInputs inputs(std::vector<std::string> layers = {"sweep.toml"}) {
    spec::StudyInputs in;
    in.cell_spec = (dir / "cell.toml").string();
    for (const auto& l : layers) in.layers.push_back((dir / l).string());
    in.figure_specs = {(dir / "fig1.toml").string(), (dir / "fig2.toml").string()};
    in.figure_settings = test_settings();
    return in;
  }
};

TEST_F(StudyTest, OneRunPerSweepHeightSharedByTheFiguresAndOnePack) {
  const auto s = spec::plan_study(inputs());
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.runs[1].fill_height, 4.0);
  EXPECT_EQ(s.runs[1].fill_height_set, "geometry.fill_height=4");
  for (const auto& r : s.runs) {
    EXPECT_TRUE(r.uses_pack);
    EXPECT_EQ(r.pack_id, s.runs[0].pack_id);  // one pack for the whole sweep
  }
  EXPECT_NE(s.runs[0].run_id, s.runs[1].run_id);
  // fig2 asks for 0.4 and 0.88 R_s: the sweep's 0.4 and 0.9 R_s runs, shared with fig1
  EXPECT_EQ(s.figures[1].pick.runs, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(s.figures[0].pick.runs, (std::vector<std::size_t>{0, 1, 2}));
  // The id a run is planned under is the id of the same spec resolved directly (what `run` checks).
  const auto direct = spec::load_cell_spec((dir / "cell.toml").string(), {s.runs[2].fill_height_set}, {(dir / "sweep.toml").string()});
  EXPECT_EQ(direct.run_id, s.runs[2].run_id);
}

TEST_F(StudyTest, PlotAndAnalysisChangesKeepTheRunsPhysicsChangesRenameThem) {
  const auto before = spec::plan_study(inputs());
  write("fig1.toml", kTitle + "[runs]\nfill_heights = \"sweep\"\n[plot]\nx = \"H/R_s\"\ninset_H = 0.8\n");
  const auto restyled = spec::plan_study(inputs());
  for (std::size_t i = 0; i < before.runs.size(); ++i) EXPECT_EQ(restyled.runs[i].run_id, before.runs[i].run_id);
  auto in = inputs();
  in.overrides = {"protocol.average_time=60"};
  const auto longer = spec::plan_study(in);
  for (std::size_t i = 0; i < before.runs.size(); ++i) {
    EXPECT_NE(longer.runs[i].run_id, before.runs[i].run_id);
    EXPECT_EQ(longer.runs[i].pack_id, before.runs[i].pack_id);  // averaging longer needs no new pack
  }
}

TEST_F(StudyTest, APresetReplacesTheSweepAndScalesRelativeHeights) {
  const auto s = spec::plan_study(inputs({"sweep.toml", "small.toml"}));
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[0].fill_height, 2.0);  // 0.4 R_s of the preset's R_s = 5
  EXPECT_EQ(s.runs[1].fill_height, 5.0);
  EXPECT_EQ(s.base.initial.pack_height, 6.0);  // 1.2 R_s follows R_s too
  EXPECT_TRUE(s.runs[0].uses_pack);            // the sweep layer's [initial] stays: presets are partial
}

TEST_F(StudyTest, ErrorsNameTheFile) {
  write("bad.toml", "[sweep]\nfill_heights = [\"0.4R_s\", \"0.4R_s\"]\n");
  try {
    spec::plan_study(inputs({"bad.toml"}));
    ADD_FAILURE() << "a sweep listing H twice was accepted";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("lists H = 4 d twice"), std::string::npos) << e.what();
  }
  write("fig2.toml", kTitle + "[runs]\nfill_heights = \"sweep\"\nmin_height = \"2R_s\"\n");
  try {
    spec::plan_study(inputs());
    ADD_FAILURE() << "a figure with no run was accepted";
  } catch (const SpecError& e) {
    EXPECT_TRUE(starts_with(e.what(), (dir / "fig2.toml").string() + ":1:1: no H of the sweep")) << e.what();
  }
  write("cell.toml", "[geometry]\nsplit_radius = 10.0\n");
  try {
    spec::plan_study(inputs({}));
    ADD_FAILURE() << "a study without a sweep was accepted";
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("needs [sweep] fill_heights"), std::string::npos) << e.what();
  }
}

TEST_F(StudyTest, RealisationsRunEveryHeightFromTheirOwnPackAndSeed) {
  const auto one = spec::plan_study(inputs());
  write("three.toml", "[study]\nrealisations = 3\n");
  const auto s = spec::plan_study(inputs({"sweep.toml", "three.toml"}));
  ASSERT_EQ(s.realisations, 3);
  ASSERT_EQ(s.runs.size(), 9u);
  std::set<std::string> packs, ids;
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto at = s.runs_at(i);
    ASSERT_EQ(at.size(), 3u);
    for (int k = 0; k < 3; ++k) {
      const auto& r = s.runs[at[static_cast<std::size_t>(k)]];
      EXPECT_EQ(r.realisation, k);
      EXPECT_EQ(r.fill_height, one.runs[i].fill_height);
      EXPECT_EQ(r.seed, spec::realisation_seed(1, k));
      EXPECT_EQ(r.config.seed, r.seed) << "the run is simulated with its realisation's seed";
      packs.insert(r.pack_id), ids.insert(r.run_id), seeds.insert(r.seed);
    }
    // realisation 0 is the spec as written: the one-realisation study's run, reused
    EXPECT_EQ(s.runs[at[0]].run_id, one.runs[i].run_id);
    EXPECT_EQ(s.runs[at[0]].pack_id, one.runs[i].pack_id);
  }
  EXPECT_EQ(packs.size(), 3u) << "one pack per realisation, shared by its heights";
  EXPECT_EQ(ids.size(), 9u);
  EXPECT_EQ(seeds.size(), 3u);
  // The figures pick heights; the plan gives each one all its realisations.
  EXPECT_EQ(s.figures[1].pick.runs, (std::vector<std::size_t>{1, 2}));
  // A realisation's id is the id of its spec resolved directly with its seed (what `run` checks).
  const auto& r = s.runs[s.runs_at(2)[1]];
  const auto direct = spec::load_cell_spec((dir / "cell.toml").string(), {r.fill_height_set, r.seed_set},
                                           {(dir / "sweep.toml").string(), (dir / "three.toml").string()});
  EXPECT_EQ(direct.run_id, r.run_id);
  // Derived seeds: deterministic, the seed itself first, and different for neighbouring study seeds.
  EXPECT_EQ(spec::realisation_seed(7, 0), 7u);
  EXPECT_EQ(spec::realisation_seed(7, 2), spec::realisation_seed(7, 2));
  EXPECT_NE(spec::realisation_seed(1, 1), spec::realisation_seed(2, 1));
  EXPECT_NE(spec::realisation_seed(1, 1), 2u);
  EXPECT_LT(spec::realisation_seed(1, 5), std::uint64_t{1} << 48) << "passable as a spec integer";
}

TEST_F(StudyTest, ABadRealisationCountIsLocated) {
  auto error_of = [&](const std::string& name, const std::string& text) {
    write(name, text);
    try {
      spec::plan_study(inputs({"sweep.toml", name}));
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "accepted: " << text;
    return std::string();
  };
  const std::string zero = error_of("zero.toml", "# none\n[study]\nrealisations = 0\n");
  EXPECT_TRUE(starts_with(zero, (dir / "zero.toml").string() + ":3:16: study.realisations: must be in [1, 1000], got 0")) << zero;
  const std::string half = error_of("half.toml", "[study]\nrealisations = 2.5\n");
  EXPECT_TRUE(starts_with(half, (dir / "half.toml").string() + ":2:16: study.realisations: expected an integer")) << half;
  const std::string typo = error_of("typo.toml", "[study]\nrealisation = 3\n");
  EXPECT_TRUE(starts_with(typo, (dir / "typo.toml").string() + ":2:1: unknown key 'realisation' in [study] (did you mean 'realisations'?)"))
      << typo;
}

}  // namespace
}  // namespace dem
