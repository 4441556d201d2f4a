// The cell spec parser's contract: defaults, "file:line:col: message" errors for every class of bad
// input, consistency checks, lengths relative to R_s, --set overrides, a resolved text that re-parses
// to the same configuration, and the key documentation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.hpp"
#include "scene/cell_config.hpp"
#include "sim/stability_guard.hpp"
#include "spec/cell_spec.hpp"
#include "support/assert_close.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

using scene::CellConfig;
using spec::parse_cell_spec;
using spec::SpecError;
using test::contains;
using test::error_of;
using test::parse;
using test::starts_with;

// Every field of CellConfig, compared exactly (a resolved spec must re-parse bit for bit).
void expect_same_config(const CellConfig& a, const CellConfig& b) {
  EXPECT_EQ(a.split_radius, b.split_radius);
  EXPECT_EQ(a.outer_radius, b.outer_radius);
  EXPECT_EQ(a.fill_height, b.fill_height);
  EXPECT_EQ(a.bottom_diameter, b.bottom_diameter);
  EXPECT_EQ(a.bottom, b.bottom);
  EXPECT_EQ(a.floor, b.floor);
  EXPECT_EQ(a.diameter, b.diameter);
  EXPECT_EQ(a.polydispersity, b.polydispersity);
  EXPECT_EQ(a.contact.normal_law, b.contact.normal_law);
  EXPECT_EQ(a.contact.k_n, b.contact.k_n);
  EXPECT_EQ(a.contact.k_t, b.contact.k_t);
  EXPECT_EQ(a.contact.gamma_n, b.contact.gamma_n);
  EXPECT_EQ(a.contact.gamma_t, b.contact.gamma_t);
  EXPECT_EQ(a.contact.mu, b.contact.mu);
  EXPECT_EQ(a.contact.mu_wall, b.contact.mu_wall);
  EXPECT_EQ(a.contact.tangential, b.contact.tangential);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.skin, b.skin);
  EXPECT_EQ(a.sort_every_rebuilds, b.sort_every_rebuilds);
  EXPECT_EQ(a.guard.max_overlap_ratio, b.guard.max_overlap_ratio);
  EXPECT_EQ(a.guard.max_speed, b.guard.max_speed);
  EXPECT_EQ(a.guard.escape_margin, b.guard.escape_margin);
  EXPECT_EQ(a.settle_ke_threshold, b.settle_ke_threshold);
  EXPECT_EQ(a.settle_max_time, b.settle_max_time);
  EXPECT_EQ(a.settle_check_interval, b.settle_check_interval);
  EXPECT_EQ(a.transient_time, b.transient_time);
  EXPECT_EQ(a.average_time, b.average_time);
  EXPECT_EQ(a.sample_interval, b.sample_interval);
  EXPECT_EQ(a.blocks, b.blocks);
  EXPECT_EQ(a.target_observable, b.target_observable);
  EXPECT_EQ(a.target_error, b.target_error);
  EXPECT_EQ(a.max_average_time, b.max_average_time);
  EXPECT_EQ(a.bin_dr, b.bin_dr);
  EXPECT_EQ(a.bin_dh, b.bin_dh);
  EXPECT_EQ(a.surface_depth, b.surface_depth);
  EXPECT_EQ(a.axis_radius, b.axis_radius);
  EXPECT_EQ(a.snapshot_interval, b.snapshot_interval);
  EXPECT_EQ(a.seed, b.seed);
}

// "section.key" of every "key = value" line of a resolved text.
std::set<std::string> keys_of(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    out.insert(section + "." + line.substr(0, line.find(" = ")));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------
// 1. Defaults

TEST(CellSpec, EmptySpecGivesThePapersDefaults) {
  const auto r = parse("");
  const CellConfig& c = r.config;
  EXPECT_EQ(c.contact.normal_law, "hertz");
  EXPECT_EQ(c.contact.k_n, 2.0e5);
  // k_t = 2/7 k_n; the parser and CellConfig may round the product differently by an ulp.
  EXPECT_CLOSE_REL(c.contact.k_t, 2.0e5 * 2.0 / 7.0, 1e-15);
  EXPECT_EQ(c.contact.gamma_n, 50.0);
  EXPECT_EQ(c.contact.gamma_t, 0.0);
  EXPECT_EQ(c.contact.mu, 0.5);
  EXPECT_EQ(c.contact.mu_wall, 0.5);
  EXPECT_EQ(c.omega, 0.014);
  EXPECT_EQ(c.dt, 1.0e-4);
  EXPECT_EQ(c.split_radius, 10.0);
  EXPECT_EQ(c.outer_radius, 1.3018 * c.split_radius);
  EXPECT_EQ(r.source, "cell.toml");

  // Everything else is CellConfig's default.
  CellConfig expected;
  expected.contact.k_t = c.contact.k_t;
  expect_same_config(c, expected);
}

TEST(CellSpec, CommentsAndEmptySectionsAlsoGiveDefaults) {
  const auto r = parse("# nothing set\n\n[geometry]\n[contact]  # still nothing\n");
  expect_same_config(r.config, parse("").config);
  EXPECT_EQ(r.text, parse("").text);
}

// ---------------------------------------------------------------------------------------------------
// 2. Errors located at "cell.toml:LINE:COL: "

TEST(CellSpecErrors, TomlSyntaxErrorIsLocated) {
  // line 3, '@' at column 6
  const std::string m = error_of("[contact]\nk_n = 2e5\nmu = @\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:6: ")) << m;
}

TEST(CellSpecErrors, UnterminatedStringIsLocated) {
  // line 2: the string opened at column 14 runs into the end of the line
  const std::string m = error_of("[contact]\nnormal_law = \"hooke\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:")) << m;
}

TEST(CellSpecErrors, UnknownSectionSuggestsTheNearestSection) {
  // line 5: "[geomtry]", the name starts at column 2
  const std::string text = "# a spec\n[contact]\nk_n = 1e5\n\n[geomtry]\nsplit_radius = 10\n";
  const std::string m = error_of(text);
  EXPECT_TRUE(starts_with(m, "cell.toml:5:2: ")) << m;
  EXPECT_TRUE(contains(m, "unknown section [geomtry]"));
  EXPECT_TRUE(contains(m, "did you mean 'geometry'?"));
}

TEST(CellSpecErrors, DottedKeysAreLocatedAtTheirFirstPart) {
  // line 2, column 1: "protocl" of the dotted key
  const std::string m = error_of("[contact]\nprotocl.blocks = 4\n");
  // a dotted key inside [contact] names a sub-table of contact: an unknown key of [contact]
  EXPECT_TRUE(starts_with(m, "cell.toml:2:1: ")) << m;
  EXPECT_TRUE(contains(m, "unknown key 'protocl' in [contact]"));

  const std::string m2 = error_of("protocl.blocks = 4\n");
  EXPECT_TRUE(starts_with(m2, "cell.toml:1:1: ")) << m2;
  EXPECT_TRUE(contains(m2, "unknown section [protocl]"));
  EXPECT_TRUE(contains(m2, "did you mean 'protocol'?"));
}

TEST(CellSpecErrors, SectionThatIsNotATable) {
  // line 2: "geometry = 3", the value at column 12
  const std::string m = error_of("# top\ngeometry = 3\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:12: ")) << m;
  EXPECT_TRUE(contains(m, "must be a table"));
}

TEST(CellSpecErrors, UnknownKeySuggestsTheNearestKey) {
  // line 3, "k_m" indented by two spaces: column 3
  const std::string m = error_of("[contact]\nk_n = 1e5\n  k_m = 3\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:3: ")) << m;
  EXPECT_TRUE(contains(m, "unknown key 'k_m' in [contact]"));
  EXPECT_TRUE(contains(m, "did you mean 'k_n'?"));
}

TEST(CellSpecErrors, UnknownKeyFarFromAnyHasNoSuggestion) {
  const std::string m = error_of("[grains]\ncolour_of_the_grains = 1\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:1: ")) << m;
  EXPECT_TRUE(contains(m, "unknown key 'colour_of_the_grains' in [grains]"));
  EXPECT_FALSE(contains(m, "did you mean"));
}

TEST(CellSpecErrors, UnknownKeyInAnInlineTable) {
  // line 1: geometry = { split_radius = 10, fil_height = 4 }; "fil_height" at column 33
  const std::string m = error_of("geometry = { split_radius = 10, fil_height = 4 }\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:1:33: ")) << m;
  EXPECT_TRUE(contains(m, "did you mean 'fill_height'?"));
}

TEST(CellSpecErrors, StringForANumber) {
  // line 2: k_n = "stiff", the value at column 7
  const std::string m = error_of("[contact]\nk_n = \"stiff\"\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:7: ")) << m;
  EXPECT_TRUE(contains(m, "contact.k_n: expected a number"));
}

TEST(CellSpecErrors, BooleanForANumber) {
  const std::string m = error_of("[drive]\nomega = true\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:9: ")) << m;
  EXPECT_TRUE(contains(m, "drive.omega: expected a number"));
}

TEST(CellSpecErrors, FloatForAnIntegerKey) {
  // line 3: blocks = 10.0, the value at column 10
  const std::string m = error_of("[protocol]\naverage_time = 50.0\nblocks = 10.0\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:10: ")) << m;
  EXPECT_TRUE(contains(m, "protocol.blocks: expected an integer"));
}

TEST(CellSpecErrors, IntegerForABoolean) {
  // line 2: floor = 1, the value at column 9
  const std::string m = error_of("[geometry]\nfloor = 1\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:9: ")) << m;
  EXPECT_TRUE(contains(m, "geometry.floor: expected true or false"));
}

TEST(CellSpecErrors, NumberForAString) {
  const std::string m = error_of("[contact]\nnormal_law = 1\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:14: ")) << m;
  EXPECT_TRUE(contains(m, "contact.normal_law: expected a string"));
}

TEST(CellSpecErrors, BadSeed) {
  const std::string neg = error_of("[run]\nseed = -3\n");
  EXPECT_TRUE(starts_with(neg, "cell.toml:2:8: ")) << neg;
  EXPECT_TRUE(contains(neg, "run.seed: expected a non-negative integer"));
  const std::string real = error_of("[run]\nseed = 1.5\n");
  EXPECT_TRUE(starts_with(real, "cell.toml:2:8: ")) << real;
}

TEST(CellSpecErrors, NegativeStiffness) {
  // line 2: k_n = -2e5, the value at column 7
  const std::string m = error_of("[contact]\nk_n = -2e5\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:7: ")) << m;
  EXPECT_TRUE(contains(m, "contact.k_n: must be > 0"));
}

TEST(CellSpecErrors, ZeroStiffnessIsOutsideTheOpenBound) {
  const std::string m = error_of("[contact]\nk_n = 0.0\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:7: ")) << m;
  EXPECT_TRUE(contains(m, "must be > 0"));
}

TEST(CellSpecErrors, NegativeFriction) {
  // line 3: "mu = -0.1" after a blank line; the value at column 6
  const std::string m = error_of("[contact]\n\nmu = -0.1\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:6: ")) << m;
  EXPECT_TRUE(contains(m, "contact.mu: must be in [0, 10]"));
}

TEST(CellSpecErrors, PolydispersityTooLarge) {
  // line 2: polydispersity = 0.7, the value at column 18
  const std::string m = error_of("[grains]\npolydispersity = 0.7\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:18: ")) << m;
  EXPECT_TRUE(contains(m, "grains.polydispersity: must be in [0, 0.5]"));
}

TEST(CellSpecErrors, TooFewBlocks) {
  // line 2: blocks = 1, the value at column 10
  const std::string m = error_of("[protocol]\nblocks = 1\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:10: ")) << m;
  EXPECT_TRUE(contains(m, "protocol.blocks: must be in [2, 1e+06], got 1"));
}

TEST(CellSpecErrors, NonFiniteNumbers) {
  const std::string nan = error_of("[contact]\nk_n = nan\n");
  EXPECT_TRUE(starts_with(nan, "cell.toml:2:7: ")) << nan;
  EXPECT_TRUE(contains(nan, "must be finite"));
  const std::string inf = error_of("[drive]\nomega = inf\n");
  EXPECT_TRUE(starts_with(inf, "cell.toml:2:9: ")) << inf;
  EXPECT_TRUE(contains(inf, "must be finite"));
}

TEST(CellSpecErrors, BadEnum) {
  // line 2: normal_law = "linear", the value at column 14
  const std::string m = error_of("[contact]\nnormal_law = \"linear\"\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:14: ")) << m;
  EXPECT_TRUE(contains(m, "contact.normal_law: must be one of \"hertz\", \"hooke\", got \"linear\""));
}

TEST(CellSpecErrors, DuplicateKeyIsRejectedAtTheSecondDefinition) {
  // line 4: the second "k_n = 2e5"; toml++ locates the redefinition at its value, column 7
  const std::string m = error_of("[contact]\nk_n = 1e5\nmu = 0.3\nk_n = 2e5\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:4:7: ")) << m;
  EXPECT_TRUE(contains(m, "'k_n'"));
}

TEST(CellSpecErrors, DuplicateSectionIsRejected) {
  // line 3: the second [contact] header
  const std::string m = error_of("[contact]\nk_n = 1e5\n[contact]\nmu = 0.3\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:")) << m;
}

TEST(CellSpecErrors, MalformedRelativeLength) {
  // line 2: fill_height = "0.4Rs", the value at column 15
  const std::string a = error_of("[geometry]\nfill_height = \"0.4Rs\"\n");
  EXPECT_TRUE(starts_with(a, "cell.toml:2:15: ")) << a;
  EXPECT_TRUE(contains(a, "geometry.fill_height: expected a number of d or a string like \"0.4R_s\", got \"0.4Rs\""));
  // line 3: outer_radius = "R_s" (no number), the value at column 16
  const std::string b = error_of("[geometry]\nsplit_radius = 10\nouter_radius = \"R_s\"\n");
  EXPECT_TRUE(starts_with(b, "cell.toml:3:16: ")) << b;
  EXPECT_TRUE(contains(b, "got \"R_s\""));
  // trailing text after R_s, and junk between the number and R_s
  EXPECT_TRUE(starts_with(error_of("[geometry]\nfill_height = \"0.4R_sx\"\n"), "cell.toml:2:15: "));
  EXPECT_TRUE(starts_with(error_of("[geometry]\nfill_height = \"0.4xR_s\"\n"), "cell.toml:2:15: "));
  EXPECT_TRUE(starts_with(error_of("[geometry]\nfill_height = \"0.4 R_s\"\n"), "cell.toml:2:15: "));
}

TEST(CellSpecErrors, RelativeLengthOnlyWhereAllowed) {
  // split_radius is R_s itself: a relative value is a type error
  const std::string m = error_of("[geometry]\nsplit_radius = \"1R_s\"\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:16: ")) << m;
  EXPECT_TRUE(contains(m, "geometry.split_radius: expected a number"));
}

TEST(CellSpecErrors, RelativeLengthOutOfRangeIsLocated) {
  // line 2: fill_height = "-0.4R_s" resolves to -4 d: out of range, at the value (column 15)
  const std::string m = error_of("[geometry]\nfill_height = \"-0.4R_s\"\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:15: ")) << m;
  EXPECT_TRUE(contains(m, "geometry.fill_height: must be > 0"));
}

TEST(CellSpecErrors, RelativeLengthThatOverflowsIsRejected) {
  // 1e308 is finite, 1e308 * R_s is not: it must not be accepted as an infinite fill height.
  const std::string m = error_of("[geometry]\nfill_height = \"1e308R_s\"\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:15: ")) << m;
  EXPECT_TRUE(contains(m, "geometry.fill_height"));
  const std::string n = error_of("[geometry]\nouter_radius = \"nanR_s\"\n");
  EXPECT_TRUE(starts_with(n, "cell.toml:2:16: ")) << n;
}

// ---------------------------------------------------------------------------------------------------
// 3. Consistency errors: located at the most recently set of the keys involved

TEST(CellSpecConsistency, OuterRadiusMustExceedSplitRadiusPlusABottomGrain) {
  // R_s + bottom grain = 10 + 1 = 11 exactly: not enough
  const std::string m = error_of("[geometry]\nsplit_radius = 10\nouter_radius = 11.0\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:3:16: geometry.outer_radius")) << m;
  EXPECT_TRUE(contains(m, "must exceed"));
  EXPECT_NO_THROW(parse("[geometry]\nsplit_radius = 10\nouter_radius = 11.5\n"));
  // a bigger bottom grain needs a bigger gap
  EXPECT_TRUE(starts_with(error_of("[geometry]\nouter_radius = 11.5\nbottom_diameter = 1.5\n"),
                          "cell.toml:3:19: geometry.outer_radius"));
  // every key at its default but one: that one is named
  EXPECT_TRUE(starts_with(error_of("[geometry]\nsplit_radius = 50\n\nouter_radius = 40\n"), "cell.toml:4:16: "));
}

TEST(CellSpecConsistency, TimeStepTooLargeForTheStiffnessStatesTheBound) {
  const std::string m = error_of("[integration]\ndt = 0.01\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:2:6: integration.dt")) << m;
  // The bound: a Hertz contact between two default grains (m_eff = 1/2) at 3 d/tau, resolved by 15 steps.
  const double bound = StabilityGuard::contact_time(contact::ContactParams{}, 3.0, 0.5, 1.0) / 15.0;
  const auto at = m.find("dt <= ");
  ASSERT_NE(at, std::string::npos) << m;
  const double stated = std::strtod(m.c_str() + at + 6, nullptr);
  EXPECT_CLOSE_REL(stated, bound, 1e-5);  // printed with 6 significant digits
  EXPECT_GT(bound, 1e-4);                 // the paper's dt passes ...
  EXPECT_LT(bound, 1e-2);                 // ... the 0.01 above does not

  // Just below the stated bound passes, just above fails.
  std::ostringstream below, above;
  below.precision(17), above.precision(17);
  below << "[integration]\ndt = " << 0.99 * bound << "\n[protocol]\nsample_interval = 0.1\n";
  above << "[integration]\ndt = " << 1.01 * bound << "\n";
  EXPECT_NO_THROW(parse(below.str()));
  EXPECT_TRUE(starts_with(error_of(above.str()), "cell.toml:2:6: integration.dt"));
  // a stiffer contact set after dt is the one pointed at
  EXPECT_TRUE(starts_with(error_of("[integration]\ndt = 5e-4\n[contact]\nk_n = 2e7\n"), "cell.toml:4:7: integration.dt"));
  // A softer contact lasts longer and allows a larger step.
  EXPECT_NO_THROW(parse("[contact]\nk_n = 1e3\n[integration]\ndt = 0.005\n[protocol]\nsample_interval = 0.1\n"));
}

TEST(CellSpecConsistency, AveragingShorterThanTheBlocksIsRejected) {
  // 10 blocks * 0.1 tau = 1 tau > 0.5 tau
  const std::string m = error_of("[protocol]\naverage_time = 0.5\nblocks = 10\nsample_interval = 0.1\n");
  EXPECT_TRUE(starts_with(m, "cell.toml:4:19: protocol.average_time")) << m;
  EXPECT_NO_THROW(parse("[protocol]\naverage_time = 1.0\nblocks = 10\nsample_interval = 0.1\n"));
}

TEST(CellSpecConsistency, OtherChecks) {
  EXPECT_TRUE(starts_with(error_of("[geometry]\nfill_height = 0.4\n"), "cell.toml:2:15: geometry.fill_height"));
  EXPECT_TRUE(starts_with(error_of("[protocol]\nsample_interval = 5e-5\n"), "cell.toml:2:19: protocol.sample_interval"));
  EXPECT_TRUE(starts_with(error_of("[measurement]\nbin_dr = 20.0\n"), "cell.toml:2:10: measurement.bin_dr"));
}

// ---------------------------------------------------------------------------------------------------
// 4. Lengths relative to R_s, and derived defaults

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
// 5. --set overrides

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
// 6. The resolved text

const char* const kEveryKey = R"([geometry]
split_radius = 12.5
outer_radius = "1.4R_s"
fill_height = "0.35R_s"
bottom_diameter = 1.1
floor = false

[grains]
diameter = 0.9
polydispersity = 0.15

[contact]
normal_law = "hooke"
k_n = 123456.789
gamma_n = 33.3
gamma_t = 1.5
mu = 0.31
mu_wall = 0.77

[drive]
omega = -0.0137
gravity = 0.98

[integration]
dt = 3.3e-5
skin = 0.25
sort_every_rebuilds = 7

[guard]
max_overlap = 0.04
max_speed = 15.5
escape_margin = 2.0

[protocol]
settle_ke_threshold = 2.5e-6
settle_max_time = 150.0
settle_check_interval = 0.25
transient_time = 12.5
average_time = 40.0
sample_interval = 0.2
blocks = 8

[measurement]
bin_dr = 0.4
bin_dh = 0.6
surface_depth = 1.5
axis_radius = 1.2

[output]
snapshot_interval = 5.0

[run]
seed = 9223372036854775807
)";

TEST(CellSpecResolved, DefaultsReparseToTheSameConfig) {
  const auto a = parse("");
  const auto b = parse(a.text);
  expect_same_config(b.config, a.config);
  EXPECT_EQ(b.text, a.text);
}

TEST(CellSpecResolved, EveryKeySetReparsesToTheSameConfig) {
  const auto a = parse(kEveryKey, {"contact.gamma_t=0.25", "geometry.fill_height=0.3R_s"});
  // spot checks that the spec was read as written
  EXPECT_EQ(a.config.outer_radius, 1.4 * 12.5);
  EXPECT_EQ(a.config.fill_height, 0.3 * 12.5);
  EXPECT_EQ(a.config.contact.gamma_t, 0.25);
  EXPECT_EQ(a.config.contact.k_t, 2.0 / 7.0 * 123456.789);
  EXPECT_EQ(a.config.seed, 9223372036854775807ull);
  EXPECT_EQ(a.config.guard.max_overlap_ratio, 0.04);

  const auto b = parse(a.text);
  expect_same_config(b.config, a.config);
  EXPECT_EQ(b.text, a.text);
}

TEST(CellSpecResolved, TextHoldsEveryKeyAndNoRelativeLengths) {
  const auto r = parse("[geometry]\nfill_height = \"0.4R_s\"\n");
  EXPECT_FALSE(contains(r.text, "R_s"));
  EXPECT_TRUE(contains(r.text, "fill_height = 4.0\n"));
  EXPECT_EQ(keys_of(r.text).size(), 47u);  // every key of the table
}

// ---------------------------------------------------------------------------------------------------
// 7. Error type, 8. key documentation, and files

TEST(CellSpec, SpecErrorIsAnInputError) {
  static_assert(std::is_base_of_v<InputError, SpecError>);
  EXPECT_THROW(parse("[contact]\nk_n = -1\n"), InputError);
  EXPECT_THROW(parse("", {"contact.k_n"}), InputError);
  EXPECT_THROW(parse("[integration]\ndt = 0.01\n"), InputError);
}

TEST(CellSpec, DescribeKeysListsEveryKeyWithUnitAndDefault) {
  const std::string doc = spec::describe_keys();
  EXPECT_TRUE(contains(doc, "contact.k_n [m g / d] default 200000.0"));
  EXPECT_TRUE(contains(doc, "geometry.fill_height ["));
  // every key of the resolved text is documented, one line each, with a unit and a default
  const auto keys = keys_of(parse("").text);
  ASSERT_FALSE(keys.empty());
  std::istringstream in(doc);
  std::string line;
  std::set<std::string> documented;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    ASSERT_NE(sp, std::string::npos) << line;
    documented.insert(line.substr(0, sp));
    EXPECT_EQ(line.compare(sp, 2, " ["), 0) << line;
    const auto close = line.find("] default ");
    ASSERT_NE(close, std::string::npos) << line;
    EXPECT_GT(close, sp + 2) << "empty unit: " << line;
  }
  EXPECT_EQ(documented, keys);
}

TEST(CellSpec, LoadFromFile) {
  const std::string path = ::testing::TempDir() + "test_cell_spec_load.toml";
  {
    std::ofstream out(path);
    out << "[geometry]\nfill_height = \"0.5R_s\"\n\n[contact]\nmu = -1\n";
  }
  try {
    spec::load_cell_spec(path);
    ADD_FAILURE() << "accepted mu = -1";
  } catch (const SpecError& e) {
    EXPECT_TRUE(starts_with(e.what(), path + ":5:6: ")) << e.what();
  }
  {
    std::ofstream out(path);
    out << "[geometry]\nfill_height = \"0.5R_s\"\n";
  }
  const auto r = spec::load_cell_spec(path, {"run.seed=3"});
  EXPECT_EQ(r.config.fill_height, 5.0);
  EXPECT_EQ(r.config.seed, 3u);
  EXPECT_EQ(r.source, path);
  std::remove(path.c_str());

  const std::string missing = ::testing::TempDir() + "no_such_spec.toml";
  EXPECT_THROW(spec::load_cell_spec(missing), SpecError);
}

TEST(CellSpecRunId, SamePhysicsSameIdWhateverTheSpelling) {
  const auto a = parse("[geometry]\nsplit_radius = 10.0\nfill_height = \"0.4R_s\"\n");
  const auto b = parse("# a comment\n[geometry]\nfill_height = 4.0   # the same H\nsplit_radius = 10\n");
  EXPECT_EQ(a.run_id.size(), 16u);
  EXPECT_EQ(a.run_id.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.run_id, parse("", {"geometry.fill_height=0.4R_s"}).run_id);
}

TEST(CellSpecRunId, OutputAndCheckpointCadenceDoNotChangeTheId) {
  const auto base = parse("");
  EXPECT_EQ(base.run_id, parse("", {"output.snapshot_interval=5"}).run_id);
  EXPECT_EQ(base.run_id, parse("", {"protocol.checkpoint_interval=0"}).run_id);
}

TEST(CellSpecRunId, EveryResultKeyChangesTheId) {
  const auto base = parse("").run_id;
  for (const char* o : {"contact.k_n=1e5", "geometry.fill_height=5.0", "run.seed=2", "drive.omega=0.02",
                        "integration.dt=5e-5", "measurement.bin_dr=1.0", "protocol.average_time=60",
                        "contact.normal_law=hooke", "geometry.floor=false", "integration.skin=0.3",
                        "geometry.bottom=random"}) {
    SCOPED_TRACE(o);
    EXPECT_NE(parse("", {o}).run_id, base);
  }
  // contact.tangential at its default stays out of the ids (runs recorded before the key keep theirs);
  // the other law changes both ids.
  const auto viscous = parse("", {"contact.tangential=viscous", "contact.gamma_t=25"});
  const auto spring = parse("", {"contact.gamma_t=25"});
  EXPECT_NE(viscous.run_id, spring.run_id);
  EXPECT_NE(viscous.pack_id, spring.pack_id);
  EXPECT_EQ(parse("", {"contact.tangential=spring"}).run_id, base);
}

TEST(CellSpec, TargetErrorIsParsedValidatedAndInTheRunIdOnlyWhenSet) {
  const auto r = parse("[protocol]\ntarget_error = \"R_c=0.005\"\nmax_average_time = 500.0\n");
  EXPECT_EQ(r.config.target_observable, "R_c_over_Rs");
  EXPECT_EQ(r.config.target_error, 0.005);
  EXPECT_EQ(r.config.max_average_time, 500.0);
  EXPECT_NE(r.run_id, parse("").run_id);
  EXPECT_EQ(r.pack_id, parse("").pack_id);  // the pack does not depend on how long a run averages
  EXPECT_EQ(parse("[protocol]\ntarget_error = \"\"\n").run_id, parse("").run_id);
  // One target, one id, however it is written.
  EXPECT_EQ(parse("[protocol]\ntarget_error = \"R_c_over_Rs=5e-3\"\nmax_average_time = 500.0\n").run_id, r.run_id);
  for (const char* bad : {"R_c", "Rc=0.1", "R_c=-1", "R_c=0.1x"}) {
    const std::string e = test::error_of(std::string("[protocol]\ntarget_error = \"") + bad + "\"\n");
    EXPECT_TRUE(test::starts_with(e, "cell.toml:2:16: ")) << e;
    EXPECT_TRUE(test::contains(e, "protocol.target_error: expected")) << e;
  }
  EXPECT_TRUE(test::contains(test::error_of("[protocol]\nmax_average_time = 100.0\n"), "needs protocol.target_error"));
  EXPECT_TRUE(test::contains(test::error_of("[protocol]\naverage_time = 50.0\ntarget_error = \"W=0.1\"\nmax_average_time = 10.0\n"),
                             "below protocol.average_time"));
}

TEST(CellSpec, TheViscousTangentialLawNeedsDampingAndCheckDtOnlyLiftsTheContactTimeCheck) {
  const std::string viscous = test::error_of("[contact]\ntangential = \"viscous\"\n");
  EXPECT_TRUE(test::starts_with(viscous, "cell.toml:2:14: "));
  EXPECT_TRUE(test::contains(viscous, "needs contact.gamma_t > 0"));
  const std::string big = "[integration]\ndt = 2e-3\n";
  const std::string refused = test::error_of(big);
  EXPECT_TRUE(test::starts_with(refused, "cell.toml:2:6: "));
  EXPECT_TRUE(test::contains(refused, "too large"));
  const auto lifted = parse(big + "check_dt = false\n");
  EXPECT_EQ(lifted.config.dt, 2e-3);
  // At a dt the check passes, lifting it changes nothing, not even the id.
  EXPECT_EQ(parse("", {"integration.check_dt=false"}).run_id, parse("").run_id);
}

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
