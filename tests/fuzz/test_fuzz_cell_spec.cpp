// Fuzzed cell specs (issue 15, item 4): experiments/cell.toml with the layers it is used with
// (experiments/sweep.toml, the presets), one layer mutated per case. Every case is refused with a
// SpecError located "file:line:col" in one of its layers, or accepted and valid: its resolved text
// re-parses to the same run and pack ids, and the simulation parameters and force field can be built.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/fuzz_cases.hpp"
#include "fuzz/mutator.hpp"
#include "scene/cell_run.hpp"
#include "sim/force_field.hpp"
#include "spec/cell_spec.hpp"

namespace dem::fuzz {
namespace {

struct Layer {
  std::string name, text;
};

// Lines a cell spec might have: sections (known, repeated, unknown), keys in and out of place.
const std::vector<std::string> kSpecLines = {
    "[geometry]", "[contact]", "[protocol]", "[initial]", "[sweep]", "[study]", "[run]", "[geometry.extra]",
    "[[geometry]]", "[bogus]", "split_radius = 5.0", "fill_height = \"0.4R_s\"", "seed = 3", "k_n = 2e5",
    "mu = 0.5", "dt = 1e-4", "source = \"state\"", "source = \"lammps\"", "file = \"cell.toml\"",
    "file = \"nonexistent.data\"", "types = { 1 = \"mobile\" }", "fill_heights = [\"0.2R_s\", \"0.2R_s\"]",
    "fill_heights = []", "realisations = 0", "target_error = \"R_c=0.01\"", "target_error = \"R_c=0\"",
    "max_average_time = 1.0", "tangential = \"viscous\"", "check_dt = false", "blocks = 1", "geometry = 1",
    "geometry.split_radius = 6", "outer_radius = \"1.0R_s\"", "pack_height = \"0.1R_s\"", "bottom = \"rings\"",
    "normal_law = \"hooke\"", "k_t = 0", "gamma_t = 0", "sample_interval = 1e-9", "x = 1", "= 1", "key ="};

// Every layer of a case must be a known name with the message's line inside it.
bool located_in(const std::string& message, const std::vector<Layer>& layers) {
  for (const Layer& l : layers)
    if (located_line_col(message, l.name, line_count(l.text))) return true;
  return false;
}

void check_valid(const spec::ResolvedSpec& r, Tally& tally, const std::string& mutation, const std::string& input) {
  // The resolved spec re-parses to the same physics (every key written out, defaults filled in).
  try {
    const spec::ResolvedSpec again = spec::parse_cell_spec(r.text, "resolved.toml");
    if (again.run_id != r.run_id || again.pack_id != r.pack_id)
      return tally.bug("the resolved text re-parses to other ids", mutation, input + "\n--- resolved:\n" + r.text);
  } catch (const std::exception& e) {
    return tally.bug(std::string("the resolved text does not re-parse: ") + e.what(), mutation, input + "\n--- resolved:\n" + r.text);
  }
  const scene::CellConfig& c = r.config;
  for (const double x : {c.split_radius, c.outer_radius, c.fill_height, c.dt, c.skin, c.contact.k_n, c.contact.k_t, c.omega,
                         c.gravity, c.average_time, c.sample_interval, r.initial.pack_height})
    if (!std::isfinite(x)) return tally.bug("accepted a non-finite value", mutation, input);
  // Every time is run as a whole number of steps (CellConfig::steps): the counts must be >= 0, not overflowed.
  for (const double t : {c.settle_max_time, c.settle_check_interval, c.transient_time, c.average_time, c.sample_interval,
                         c.max_average_time, c.checkpoint_interval, c.snapshot_interval, 10.0 * c.average_time, 2.0})
    if (c.steps(t) < 0 || static_cast<double>(c.steps(t)) > 2.0 * t / c.dt + 1.0)
      return tally.bug("accepted a time whose step count overflows (" + std::to_string(t) + " tau at dt = " + std::to_string(c.dt) + ")",
                       mutation, input);
  for (const double h : r.sweep_heights)
    if (!(std::isfinite(h) && h > 0.0)) return tally.bug("accepted a sweep height that is not finite and > 0", mutation, input);
  try {
    const SimulationParams p = scene::simulation_params(c);
    (void)make_force_field(p.contact, p.walls, p.gravity);
  } catch (const std::exception& e) {
    return tally.bug(std::string("accepted, but its simulation cannot be set up: ") + e.what(), mutation, input);
  }
  tally.accepted();
}

// Inputs the fuzzer found accepted, fixed at the parser: times that overflow the step counter
// (`shear3d check` printed "average -9223372036854775808" steps).
TEST(FuzzCellSpec, Regressions) {
  const fs::path exp = experiments_dir();
  const std::string cell = (exp / "cell.toml").string(), text = slurp(cell);
  const std::string smoke = (exp / "presets" / "smoke.toml").string();
  auto error_of = [&](const std::string& preset, const std::vector<std::string>& overrides) {
    try {
      (void)spec::parse_cell_spec(text, cell, overrides, {{preset, smoke}});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string preset = slurp(smoke);
  std::string big = preset;
  big.replace(big.find("average_time = 80.0"), 19, "average_time = 1e18");
  EXPECT_EQ(error_of(big, {}), smoke + ":13:16: protocol.average_time = 1e+18 tau: more than 2^53 steps of integration.dt = 0.0005 tau "
                                       "(the longest averaging is 10 x average_time)");
  std::string tiny = preset;
  tiny.replace(tiny.find("dt = 5.0e-4"), 11, "dt = 1e-308");
  EXPECT_EQ(error_of(tiny, {}).rfind(smoke + ":9:6: protocol.settle_max_time = 200 tau: more than 2^53 steps", 0), 0u) << error_of(tiny, {});
  EXPECT_EQ(error_of(preset, {"protocol.transient_time=1e300"}).rfind("--set 'protocol.transient_time=1e300':1:25: protocol.transient_time", 0), 0u)
      << error_of(preset, {"protocol.transient_time=1e300"});
}

TEST(FuzzCellSpec, MutatedLayersAreRefusedLocatedOrValid) {
  const fs::path exp = experiments_dir();
  const Layer cell{(exp / "cell.toml").string(), slurp(exp / "cell.toml")};
  const Layer sweep{(exp / "sweep.toml").string(), slurp(exp / "sweep.toml")};
  std::vector<std::vector<Layer>> seeds = {{cell}, {cell, sweep}};
  for (const char* preset : {"smoke", "default", "paper", "large"}) {
    const fs::path p = exp / "presets" / (std::string(preset) + ".toml");
    seeds.push_back({cell, sweep, Layer{p.string(), slurp(p)}});
  }
  for (const auto& seed : seeds) {  // the seeds themselves are valid
    std::vector<spec::SpecLayer> presets;
    for (std::size_t k = 1; k < seed.size(); ++k) presets.push_back({seed[k].text, seed[k].name});
    ASSERT_NO_THROW(spec::parse_cell_spec(seed[0].text, seed[0].name, {}, presets));
  }

  Mutator m(kSeed + 1, kSpecLines);
  Tally tally("cell spec (experiments/cell.toml, sweep.toml, presets)");
  const int n = case_count(4000);
  for (int i = 0; i < n; ++i) {
    std::vector<Layer> layers = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const std::size_t target = m.below(layers.size());
    layers[target].text = m.text(layers[target].text);
    const std::string mutation = "case " + std::to_string(i) + ", layer " + layers[target].name + ": " + m.describe();
    std::vector<spec::SpecLayer> presets;
    for (std::size_t k = 1; k < layers.size(); ++k) presets.push_back({layers[k].text, layers[k].name});
    try {
      const spec::ResolvedSpec r = spec::parse_cell_spec(layers[0].text, layers[0].name, {}, presets);
      check_valid(r, tally, mutation, layers[target].text);
    } catch (const InputError& e) {  // SpecError, or any other bad-input error
      if (located_in(e.what(), layers)) tally.refused();
      else tally.bug(std::string("refused without a location in its layers: ") + e.what(), mutation, layers[target].text);
    } catch (const std::exception& e) {
      tally.bug(std::string("threw something other than an InputError: ") + e.what(), mutation, layers[target].text);
    } catch (...) {
      tally.bug("threw a non-std exception", mutation, layers[target].text);
    }
  }
  EXPECT_EQ(tally.bugs(), 0);
}

}  // namespace
}  // namespace dem::fuzz
