// Fuzzed accuracy-study specs (issue 15, item 4): experiments/accuracy/default.toml and smoke.toml. Every
// case is refused with a SpecError located "file:line:col", or accepted and valid: every number finite
// (tolerances, the paper's values, extrapolate_to, claim_tolerance), heights > 0, one reference row per
// knob, and every row's overrides resolve over experiments/cell.toml as the study's plan resolves them
// (accepted, or refused with a located SpecError: the plan then points at the row).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/fuzz_cases.hpp"
#include "fuzz/mutator.hpp"
#include "spec/accuracy_spec.hpp"
#include "spec/cell_spec.hpp"

namespace dem::fuzz {
namespace {

const std::vector<std::string> kAccuracyLines = {
    "[accuracy]", "[[observable]]", "[[knob]]", "[observable]", "[knob]", "[[accuracy]]", "title = \"t\"",
    "base = \"smoke\"", "base = \"nonexistent\"", "realisations = 0", "realisations = 1001", "presets = [1]",
    "tolerance = { R_c_over_Rs = inf }", "tolerance = { nope = 1 }", "name = \"R_c_over_Rs\"", "name = \"H_star_over_Rs\"",
    "H = \"0.4R_s\"", "H = \"infR_s\"", "H = 0.4", "paper = nan", "paper_error = -1", "paper_error = inf",
    "key = \"geometry.split_radius\"", "key = \"\"", "values = [1, 1]", "values = [{ label = \"x\" }]",
    "values = [{ value = 1, set = [\"x\"] }]", "reference = 99", "sweep = [\"none\"]", "sweep_reference = 1",
    "extrapolate_to = inf", "extrapolate_to = 1e308", "claim = \"c\"", "claim_tolerance = inf", "name = \"Bad Name\""};

bool finite_spec(const spec::AccuracySpec& s, std::string& why) {
  for (const auto& [obs, tol] : s.tolerance)
    if (!(std::isfinite(tol) && tol > 0.0)) return why = "tolerance of " + obs + " not finite and > 0", false;
  for (const auto& o : s.observables) {
    if (!o.sweep && !(std::isfinite(o.h_over_rs) && o.h_over_rs > 0.0)) return why = "observable H not finite and > 0", false;
    if (!std::isfinite(o.paper) || !(std::isfinite(o.paper_error) && o.paper_error >= 0.0))
      return why = "observable paper / paper_error not finite", false;
  }
  for (const auto& k : s.knobs) {
    if (!(std::isfinite(k.extrapolate_to) && k.extrapolate_to >= 0.0)) return why = "extrapolate_to not finite", false;
    if (!(std::isfinite(k.claim_tolerance) && k.claim_tolerance >= 0.0)) return why = "claim_tolerance not finite", false;
    int references = 0;
    for (const auto& r : k.rows) references += r.reference;
    if (k.rows.empty() || references != 1) return why = "knob '" + k.name + "' without exactly one reference row", false;
  }
  return true;
}

// Inputs the fuzzer found accepted, fixed at the parser: non-finite numbers (nan, inf, "infR_s") where
// a finite one is meant.
TEST(FuzzAccuracySpec, Regressions) {
  const fs::path file = experiments_dir() / "accuracy" / "smoke.toml";
  const std::string text = slurp(file);
  auto error_of = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    try {
      (void)spec::parse_accuracy_spec(t, file.string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string f = file.string();
  EXPECT_EQ(error_of("R_c_over_Rs = 0.08", "R_c_over_Rs = inf"),
            f + ":12:29: accuracy.tolerance.R_c_over_Rs: expected a finite number > 0");
  EXPECT_EQ(error_of("H = \"0.4R_s\"", "H = \"infR_s\""),
            f + ":16:5: observable.H: expected a height relative to each row's R_s, like \"0.4R_s\"");
  EXPECT_EQ(error_of("paper = 0.18", "paper = nan"), f + ":29:9: observable.paper: expected a finite number");
  EXPECT_EQ(error_of("paper_error = 0.02", "paper_error = inf"), f + ":33:15: observable.paper_error: expected a finite number");
  EXPECT_EQ(error_of("extrapolate_to = 29.2", "extrapolate_to = inf"),
            f + ":42:18: knob.extrapolate_to: expected the R_s (d) to extrapolate to, finite and > 0");
  EXPECT_EQ(error_of("claim_tolerance = 0.25", "claim_tolerance = inf"), f + ":72:19: knob.claim_tolerance: expected a finite fraction > 0");
  // An integer no double holds: toml++ gives no value, which was dereferenced (undefined behaviour:
  // accepted or refused depending on the build).
  EXPECT_EQ(error_of("W_over_Rs = 0.08", "W_over_Rs = -9223372036854775808"),
            f + ":12:47: accuracy.tolerance.W_over_Rs: expected a finite number > 0");
  EXPECT_EQ(error_of("sweep = [4.5, 6]", "sweep = [9223372036854775807, 6]"),
            f + ":41:10: knob 'size' has no value or label '9223372036854775807'");
}

TEST(FuzzAccuracySpec, MutatedStudiesAreRefusedLocatedOrValid) {
  const fs::path exp = experiments_dir();
  const std::string cell = (exp / "cell.toml").string(), cell_text = slurp(cell);
  const std::string sweep = (exp / "sweep.toml").string(), sweep_text = slurp(sweep);
  std::vector<std::pair<std::string, std::string>> seeds;
  for (const char* study : {"default", "smoke"}) {
    const fs::path p = exp / "accuracy" / (std::string(study) + ".toml");
    seeds.push_back({p.string(), slurp(p)});
    ASSERT_NO_THROW(spec::parse_accuracy_spec(seeds.back().second, seeds.back().first));
  }
  // A row resolved over the cell spec, as the plan does (cached: most rows of a mutated spec are unchanged).
  std::map<std::string, std::string> resolved;  // key -> "" (accepted), a message, or "BUG: ..."
  auto resolve_row = [&](const spec::AccuracySpec& s, const spec::AccuracyRowSpec& row) -> std::string {
    std::vector<std::string> overrides = {"study.realisations=" + std::to_string(s.realisations)};
    overrides.insert(overrides.end(), row.overrides.begin(), row.overrides.end());
    std::vector<std::string> presets = {s.base};
    if (!row.preset.empty()) presets.push_back(row.preset);
    std::string key;
    for (const auto& o : overrides) key += o + '\n';
    for (const auto& p : presets) key += "preset " + p + '\n';
    if (const auto it = resolved.find(key); it != resolved.end()) return it->second;
    std::vector<spec::SpecLayer> layers = {{sweep_text, sweep}};
    for (const auto& p : presets) {
      const fs::path file = exp / "presets" / (p + ".toml");
      std::error_code ec;
      if (!fs::is_regular_file(file, ec)) return resolved[key] = "";  // the plan refuses a missing preset by name
      layers.push_back({slurp(file), file.string()});
    }
    std::string out;
    try {
      (void)spec::parse_cell_spec(cell_text, cell, overrides, layers);
    } catch (const InputError& e) {
      bool ok = located_line_col(e.what(), cell, line_count(cell_text));
      for (const auto& l : layers) ok = ok || located_line_col(e.what(), l.name, line_count(l.text));
      for (const auto& o : overrides) ok = ok || located_line_col(e.what(), set_label(o), 1);
      if (!ok) out = std::string("BUG: a row's overrides are refused without a location: ") + e.what();
    } catch (const std::exception& e) {
      out = std::string("BUG: a row's overrides threw something other than an InputError: ") + e.what();
    }
    return resolved[key] = out;
  };

  Mutator m(kSeed + 4, kAccuracyLines);
  Tally tally("accuracy spec (experiments/accuracy/*.toml)");
  const int n = case_count(3000);
  for (int i = 0; i < n; ++i) {
    const auto& [name, seed] = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const std::string text = m.text(seed);
    const std::string mutation = "case " + std::to_string(i) + ", " + name + ": " + m.describe();
    try {
      const spec::AccuracySpec s = spec::parse_accuracy_spec(text, name);
      std::string why;
      if (!finite_spec(s, why)) {
        tally.bug("accepted, but " + why, mutation, text);
        continue;
      }
      for (const auto& k : s.knobs)
        for (const auto& r : k.rows)
          if (const std::string e = resolve_row(s, r); e.rfind("BUG: ", 0) == 0 && why.empty()) why = e;
      if (!why.empty()) tally.bug(why, mutation, text);
      else tally.accepted();
      trace(mutation + ": accepted");
    } catch (const InputError& e) {
      trace(mutation + ": " + e.what());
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
