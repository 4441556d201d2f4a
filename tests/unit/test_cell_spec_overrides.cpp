// What sets a cell spec's values besides its text: lengths relative to R_s and derived defaults, --set
// overrides (typed as in TOML, winning over the file, bad ones named), and presets merged over the base.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "scene/cell_config.hpp"
#include "spec/cell_spec.hpp"
#include "support/assert_close.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

using spec::SpecError;
using test::contains;
using test::error_of;
using test::parse;
using test::starts_with;

// ---------------------------------------------------------------------------------------------------
// Lengths relative to R_s, and derived defaults

TEST(CellSpecRelative, FillHeightRelativeToSplitRadius) {
  EXPECT_EQ(parse("[geometry]\nsplit_radius = 10\nfill_height = \"0.4R_s\"\n").config.fill_height, 4.0);
  // the order of the keys does not matter: R_s is known when relative lengths are resolved
  EXPECT_EQ(parse("[geometry]\nfill_height = \"0.5R_s\"\nsplit_radius = 12\n").config.fill_height, 6.0);
}

TEST(CellSpecRelative, OuterRadiusDefaultFollowsSplitRadius) {
  const auto c = parse("[geometry]\nsplit_radius = 20\n").config;
  EXPECT_EQ(c.outer_radius, 1.3018 * 20.0);
}

TEST(CellSpecRelative, ExplicitOuterRadiusWins) {
  EXPECT_EQ(parse("[geometry]\nsplit_radius = 20\nouter_radius = 30\n").config.outer_radius, 30.0);
  EXPECT_EQ(parse("[geometry]\nsplit_radius = 20\nouter_radius = \"1.5R_s\"\n").config.outer_radius, 30.0);
}

TEST(CellSpecRelative, TangentialStiffnessFollowsNormalUnlessSet) {
  EXPECT_EQ(parse("[contact]\nk_n = 1e5\n").config.contact.k_t, 1e5 * 2.0 / 7.0);  // as contact_params.hpp computes it
  EXPECT_EQ(parse("").config.contact.k_t, contact::ContactParams{}.k_t);
  EXPECT_CLOSE_REL(parse("[contact]\nk_n = 1e5\n").config.contact.k_t, 1e5 * 2.0 / 7.0, 1e-15);
  EXPECT_EQ(parse("[contact]\nk_n = 1e5\nk_t = 1000\n").config.contact.k_t, 1000.0);
  EXPECT_EQ(parse("[contact]\nk_t = 1000\nk_n = 1e5\n").config.contact.k_t, 1000.0);
  // k_t = 0 is allowed for frictionless grains, and rejected where it would silently drop friction.
  EXPECT_EQ(parse("[contact]\nk_t = 0\nmu = 0\nmu_wall = 0\n").config.contact.k_t, 0.0);
  EXPECT_THROW(parse("[contact]\nk_t = 0\n"), SpecError);
}

// ---------------------------------------------------------------------------------------------------
// --set overrides

TEST(CellSpecOverrides, ValuesAreTypedAsInTomlAndBareWordsAreStrings) {
  const auto c = parse("", {"geometry.fill_height=0.6R_s", "contact.normal_law=hooke", "run.seed=42"}).config;
  EXPECT_EQ(c.fill_height, 6.0);
  EXPECT_EQ(c.contact.normal_law, "hooke");
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(parse("", {"contact.normal_law=\"hooke\""}).config.contact.normal_law, "hooke");
  EXPECT_EQ(parse("", {"geometry.floor=false"}).config.floor, false);
}

TEST(CellSpecOverrides, OverrideWinsOverTheFile) {
  EXPECT_EQ(parse("[geometry]\nfill_height = 5.0\n", {"geometry.fill_height=3.0"}).config.fill_height, 3.0);
  EXPECT_EQ(parse("[geometry]\nfill_height = 5.0\n", {"geometry.fill_height=0.3R_s"}).config.fill_height, 3.0);
  // a relative value in the file is replaced by an absolute override, not resolved after it
  EXPECT_EQ(parse("[geometry]\nfill_height = \"0.4R_s\"\n", {"geometry.fill_height=2.5"}).config.fill_height, 2.5);
  EXPECT_EQ(parse("[contact]\nnormal_law = \"hertz\"\n", {"contact.normal_law=hooke"}).config.contact.normal_law,
            "hooke");
  // the later of two overrides wins
  EXPECT_EQ(parse("", {"run.seed=5", "run.seed=6"}).config.seed, 6u);
  EXPECT_EQ(parse("", {"geometry.fill_height=2.5", "geometry.fill_height=0.3R_s"}).config.fill_height, 3.0);
  EXPECT_EQ(parse("", {"geometry.fill_height=0.3R_s", "geometry.fill_height=2.5"}).config.fill_height, 2.5);
  // derived values follow the overridden ones
  const auto c = parse("[geometry]\nsplit_radius = 10\nfill_height = \"0.4R_s\"\n", {"geometry.split_radius=20"}).config;
  EXPECT_EQ(c.fill_height, 8.0);
  EXPECT_EQ(c.outer_radius, 1.3018 * 20.0);
  EXPECT_EQ(parse("[contact]\nk_n = 1e5\n", {"contact.k_n=3e5"}).config.contact.k_t, 2.0 / 7.0 * 3e5);
}

TEST(CellSpecOverrides, BadOverridesNameTheOverride) {
  struct Case {
    std::string set;
    std::string location;  // ":line:col: " inside the override text
    std::string says;
  };
  const std::vector<Case> cases = {
      {"contact.k_n=-1", ":1:13: ", "contact.k_n: must be > 0"},
      {"nosuchsection.x=1", ":1:1: ", "unknown section [nosuchsection]"},
      {"contact.k_m=1", ":1:9: ", "did you mean 'k_n'?"},
      {"geometry=3", ":1:1: ", "section.key"},
      {"contact.k_n", ":1:1: ", "section.key=value"},
      {"=3", ":1:1: ", "section.key=value"},
      {"protocol.blocks=2.5", ":1:17: ", "protocol.blocks: expected an integer"},
      {"geometry.fill_height=0.6Rs", ":1:22: ", "expected a number of d or a string like"},
      {"geometry.fill_height=-0.6R_s", ":1:22: ", "geometry.fill_height: must be > 0"},
      {"contact.normal_law=linear", ":1:20: ", "must be one of"},
      {"contact.k_n=[1", ":1:13: ", ""},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.set);
    const std::string m = error_of("[contact]\nk_n = 1e5\n", {k.set});
    EXPECT_TRUE(starts_with(m, "--set '" + k.set + "'" + k.location)) << m;
    EXPECT_TRUE(contains(m, k.says));
  }
}

TEST(CellSpecOverrides, ConsistencyErrorsAfterOverrides) {
  const std::string m = error_of("", {"integration.dt=0.01"});
  EXPECT_TRUE(starts_with(m, "--set 'integration.dt=0.01':1:16: integration.dt")) << m;
}

// ---------------------------------------------------------------------------------------------------
// Presets

TEST(CellSpecPresets, PresetsMergeOverTheBaseAndOverridesWinLast) {
  const std::string base = "[geometry]\nsplit_radius = 10.0\nfill_height = \"0.4R_s\"\n[protocol]\naverage_time = 50.0\n";
  const spec::SpecLayer small{"[geometry]\nsplit_radius = 6.0\n[protocol]\naverage_time = 10.0\n", "presets/small.toml"};
  const spec::SpecLayer later{"[protocol]\naverage_time = 12.0\n", "presets/later.toml"};
  const auto r = spec::parse_cell_spec(base, "cell.toml", {}, {small, later});
  EXPECT_EQ(r.config.split_radius, 6.0);
  EXPECT_EQ(r.config.fill_height, 0.4 * 6.0);         // relative lengths resolve against the merged R_s
  EXPECT_EQ(r.config.outer_radius, 1.3018 * 6.0);
  EXPECT_EQ(r.config.average_time, 12.0);             // the later preset wins
  EXPECT_EQ(r.source, "cell.toml + presets/small.toml + presets/later.toml");
  const auto o = spec::parse_cell_spec(base, "cell.toml", {"protocol.average_time=7"}, {small, later});
  EXPECT_EQ(o.config.average_time, 7.0);              // --set wins over every preset
  EXPECT_NE(r.run_id, spec::parse_cell_spec(base, "cell.toml").run_id);
}

TEST(CellSpecPresets, ErrorsInAPresetNameThePresetFile) {
  const spec::SpecLayer bad{"[contact]\nk_n = -1.0\n", "presets/bad.toml"};
  const spec::SpecLayer typo{"[geometry]\nsplit_radus = 6.0\n", "presets/typo.toml"};
  const spec::SpecLayer syntax{"[geometry\n", "presets/syntax.toml"};
  for (const auto& [layer, prefix] : {std::pair{bad, "presets/bad.toml:2:7: "}, std::pair{typo, "presets/typo.toml:2:1: "},
                                      std::pair{syntax, "presets/syntax.toml:1:"}}) {
    try {
      spec::parse_cell_spec("", "cell.toml", {}, {layer});
      ADD_FAILURE() << "no error for " << layer.name;
    } catch (const spec::SpecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace dem
