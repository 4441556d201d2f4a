// The cell spec parser's errors: every class of bad input is located at "cell.toml:LINE:COL: " (TOML
// syntax, unknown sections and keys with the nearest suggested, wrong types, values out of range,
// duplicates, malformed relative lengths).
#include <gtest/gtest.h>

#include <string>

#include "spec/cell_spec.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

using test::contains;
using test::error_of;
using test::starts_with;

// ---------------------------------------------------------------------------------------------------
// Errors located at "cell.toml:LINE:COL: "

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

}  // namespace
}  // namespace dem
