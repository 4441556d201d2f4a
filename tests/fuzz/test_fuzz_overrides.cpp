// Fuzzed --set overrides (issue 15, item 4), applied as the CLI applies them: over experiments/cell.toml
// (and sweep.toml) through parse_cell_spec. Seeds: every key at its default (from `shear3d keys`), the
// overrides the project's scripts and docs use, and the rows of the accuracy studies. Every case is
// refused with a SpecError located "--set '<text>':line:col" (or in a layer, for a cross-key check), or
// accepted and valid: its resolved text re-parses to the same ids.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/fuzz_cases.hpp"
#include "fuzz/mutator.hpp"
#include "spec/accuracy_spec.hpp"
#include "spec/cell_spec.hpp"

namespace dem::fuzz {
namespace {

// "section.key=default" for every key `shear3d keys` lists.
std::vector<std::string> default_overrides() {
  std::vector<std::string> out;
  std::istringstream in(spec::describe_keys());
  std::string line;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    const auto def = line.find("] default ");
    const auto ids = line.find(" {", def);
    if (sp == std::string::npos || def == std::string::npos || ids == std::string::npos) continue;
    out.push_back(line.substr(0, sp) + "=" + line.substr(def + 10, ids - def - 10));
  }
  return out;
}

const std::vector<std::string> kUsed = {
    "contact.k_n=2e4", "drive.omega=0.02", "geometry.bottom=random", "geometry.bottom=rings",
    "geometry.fill_height=0.8R_s", "geometry.fill_height=1.5", "geometry.split_radius=4", "guard.max_speed=0.05",
    "initial.file=", "initial.file=pack.data", "initial.pack_height=0.9R_s", "initial.source=pack",
    "integration.dt=5e-4", "protocol.average_time=4.0", "protocol.blocks=4", "protocol.checkpoint_interval=0.1",
    "protocol.transient_time=0.5", "run.seed=7", "study.realisations=3", "protocol.target_error=R_c=0.005",
    "protocol.max_average_time=100", "integration.check_dt=false", "sweep.fill_heights=[2.0, 3.5]",
    "initial.types={ 1 = \"mobile\", 2 = \"frozen\" }", "contact.normal_law=hooke", "contact.tangential=viscous"};

const std::vector<std::string> kOverrideBits = {"=", ".", "geometry.", ".split_radius", "geometry.split_radius=",
                                                "[geometry]", "\n", "a.b.c=1", "x=1"};

bool located(const std::string& message, const std::vector<std::string>& overrides, const std::string& base,
             const std::string& base_text, const std::string& sweep, const std::string& sweep_text) {
  for (const auto& o : overrides)
    if (located_line_col(message, set_label(o), 1)) return true;
  return located_line_col(message, base, line_count(base_text)) || located_line_col(message, sweep, line_count(sweep_text));
}

// Inputs the fuzzer found mishandled, fixed at the parser.
TEST(FuzzOverrides, Regressions) {
  const std::string cell = (experiments_dir() / "cell.toml").string(), text = slurp(cell);
  auto error_of = [&](const std::string& o) {
    try {
      (void)spec::parse_cell_spec(text, cell, {o});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // A NUL in an override cut the message (what() is a C string) before its location.
  EXPECT_EQ(error_of(std::string("integration.dt=") + '\0' + "1.949e-3"),
            "--set 'integration.dt=\\x001.949e-3':1:16: control character 0x00 in the override: write section.key=value on one line");
  // A line break let one --set set other keys too.
  EXPECT_EQ(error_of("run.seed=2\ngeometry.split_radius=5").rfind("--set 'run.seed=2\\x0ageometry.split_radius=5':1:11: control character 0x0a", 0), 0u);
}

TEST(FuzzOverrides, MutatedSetValuesAreRefusedLocatedOrValid) {
  const fs::path exp = experiments_dir();
  const std::string base = (exp / "cell.toml").string(), base_text = slurp(base);
  const std::string sweep = (exp / "sweep.toml").string(), sweep_text = slurp(sweep);
  std::vector<std::string> seeds = default_overrides();
  ASSERT_GT(seeds.size(), 40u);
  seeds.insert(seeds.end(), kUsed.begin(), kUsed.end());
  for (const char* study : {"default", "smoke"})
    for (const auto& knob : spec::load_accuracy_spec((exp / "accuracy" / (std::string(study) + ".toml")).string()).knobs)
      for (const auto& row : knob.rows) seeds.insert(seeds.end(), row.overrides.begin(), row.overrides.end());

  Mutator m(kSeed + 2, kOverrideBits);
  Tally tally("--set overrides (over experiments/cell.toml + sweep.toml)");
  const int n = case_count(4000);
  int seeds_valid = 0;
  for (int i = 0; i < n; ++i) {
    const std::string& seed = seeds[static_cast<std::size_t>(i) % seeds.size()];
    // One mutated override, sometimes after a valid one (a later --set wins over an earlier).
    std::vector<std::string> overrides;
    if (m.chance(25)) overrides.push_back(m.pick(seeds));
    const std::string mutated = i < static_cast<int>(seeds.size()) ? seed : m.text(seed);
    overrides.push_back(mutated);
    const std::string mutation = "case " + std::to_string(i) + ", seed '" + seed + "': " + (i < static_cast<int>(seeds.size()) ? "none" : m.describe());
    std::string input;
    for (const auto& o : overrides) input += "--set '" + o + "'\n";
    try {
      const spec::ResolvedSpec r = spec::parse_cell_spec(base_text, base, overrides, {{sweep_text, sweep}});
      const spec::ResolvedSpec again = spec::parse_cell_spec(r.text, "resolved.toml");
      if (again.run_id != r.run_id) tally.bug("the resolved text re-parses to another run id", mutation, input + r.text);
      else tally.accepted();
      seeds_valid += i < static_cast<int>(seeds.size());
    } catch (const InputError& e) {
      if (located(e.what(), overrides, base, base_text, sweep, sweep_text)) tally.refused();
      else tally.bug(std::string("refused without a location: ") + e.what(), mutation, input);
    } catch (const std::exception& e) {
      tally.bug(std::string("threw something other than an InputError: ") + e.what(), mutation, input);
    } catch (...) {
      tally.bug("threw a non-std exception", mutation, input);
    }
  }
  // Most seeds are valid as they stand (a few need another key, e.g. initial.source=lammps needs types).
  EXPECT_GT(seeds_valid, static_cast<int>(seeds.size()) * 3 / 4);
  EXPECT_EQ(tally.bugs(), 0);
}

}  // namespace
}  // namespace dem::fuzz
