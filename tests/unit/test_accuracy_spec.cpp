// The accuracy study spec (spec/accuracy_spec.hpp): rows from plain values and value tables, the
// reference and sweep marks, and a located error for every kind of bad input.
#include <gtest/gtest.h>

#include "spec/accuracy_spec.hpp"
#include "spec/cell_spec.hpp"
#include "support/spec_checks.hpp"

namespace dem {
namespace {

const std::string kHead = "[accuracy]\ntitle = \"t\"\nbase = \"smoke\"\nrealisations = 2\npresets = [\"smoke\"]\n"
                          "[[observable]]\nname = \"R_c_over_Rs\"\nH = \"0.4R_s\"\n[[observable]]\nname = \"H_star_over_Rs\"\n";

std::string error_of(const std::string& text) {
  try {
    spec::parse_accuracy_spec(text, "acc.toml");
  } catch (const spec::SpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(AccuracySpec, ReadsRowsReferencesAndSweeps) {
  const auto s = spec::parse_accuracy_spec(
      kHead + "[[knob]]\nname = \"dt\"\ntitle = \"time step\"\nkey = \"integration.dt\"\nvalues = [2.5e-4, 5e-4, "
              "{ value = 3e-3, set = [\"integration.check_dt=false\"] }]\nreference = 2.5e-4\nsweep = [5e-4, 3e-3]\n"
              "sweep_reference = 5e-4\n"
              "[[knob]]\nname = \"effects\"\ntitle = \"e\"\nvalues = [{ label = \"all\" }, { label = \"Hooke\", set = "
              "[\"contact.normal_law=hooke\"], preset = \"x\" }]\nreference = \"all\"\nclaim = \"c\"\nclaim_tolerance = 0.2\n"
              "[[knob]]\nname = \"size\"\ntitle = \"R_s\"\nkey = \"geometry.split_radius\"\nvalues = [6, 8]\nreference = 8\n"
              "extrapolate_to = 29.2\n",
      "acc.toml");
  EXPECT_EQ(s.base, "smoke");
  EXPECT_EQ(s.realisations, 2);
  ASSERT_EQ(s.observables.size(), 2u);
  EXPECT_DOUBLE_EQ(s.observables[0].h_over_rs, 0.4);
  EXPECT_TRUE(s.observables[1].sweep);
  ASSERT_EQ(s.knobs.size(), 3u);
  const auto& dt = s.knobs[0].rows;
  ASSERT_EQ(dt.size(), 3u);
  EXPECT_EQ(dt[0].label, "0.00025");
  EXPECT_EQ(dt[0].overrides, std::vector<std::string>{"integration.dt=0.00025"});
  EXPECT_TRUE(dt[0].reference);
  EXPECT_FALSE(dt[1].reference);
  EXPECT_EQ(dt[1].label, "5e-4");  // the exponent without its padding zero
  EXPECT_TRUE(dt[1].sweep);
  // H* is judged against the named sweep row, the rest against the reference; without the key: the reference.
  EXPECT_TRUE(dt[1].sweep_reference);
  EXPECT_FALSE(dt[0].sweep_reference);
  EXPECT_FALSE(dt[2].sweep_reference);
  EXPECT_TRUE(s.knobs[2].rows[1].sweep_reference);
  EXPECT_EQ(dt[2].overrides, (std::vector<std::string>{"integration.dt=0.003", "integration.check_dt=false"}));
  EXPECT_EQ(dt[2].where, "acc.toml:15:25");
  const auto& e = s.knobs[1];
  EXPECT_TRUE(e.rows[0].overrides.empty());
  EXPECT_EQ(e.rows[1].preset, "x");
  EXPECT_EQ(e.claim, "c");
  EXPECT_DOUBLE_EQ(e.claim_tolerance, 0.2);
  EXPECT_TRUE(s.knobs[2].rows[1].reference);  // 8 names the integer value 8
  EXPECT_DOUBLE_EQ(s.knobs[2].extrapolate_to, 29.2);
}

TEST(AccuracySpec, EveryErrorIsLocated) {
  const std::string knob = "[[knob]]\nname = \"dt\"\ntitle = \"t\"\nkey = \"integration.dt\"\nvalues = [1e-4, 5e-4]\n";
  struct Case {
    std::string text, where, what;
  };
  const std::vector<Case> cases = {
      {kHead + knob + "reference = 1e-4\nrefrence = 1\n", "acc.toml:17:1", "did you mean 'reference'"},
      {kHead + knob + "reference = 2e-4\n", "acc.toml:16:13", "no value or label '2e-4'"},
      {kHead + knob + "reference = 1e-4\nsweep = [3e-4]\n", "acc.toml:17:10", "no value or label"},
      {kHead + knob + "reference = 1e-4\nsweep = [5e-4]\nsweep_reference = 1e-4\n", "acc.toml:18:19", "not one of the knob's sweep rows"},
      {kHead + "[[knob]]\nname = \"dt\"\ntitle = \"t\"\nvalues = [1e-4]\nreference = 1e-4\n", "acc.toml:14:11", "has no key"},
      {kHead + "[[knob]]\nname = \"Dt\"\ntitle = \"t\"\nkey = \"k\"\nvalues = [1]\nreference = 1\n", "acc.toml:12:8", "lower-case"},
      {kHead + knob + "reference = 1e-4\nclaim = \"x\"\n", "acc.toml:17:9", "needs claim_tolerance"},
      {kHead + knob + "values2 = 1\nreference = 1e-4\n", "acc.toml:16:1", "unknown key 'values2'"},
      {"[accuracy]\ntitle = \"t\"\nbase = \"b\"\n[[observable]]\nname = \"a\"\n", "acc.toml:4:1", "needs H"},
      {"[accuracy]\ntitle = \"t\"\nbase = \"b\"\n[[observable]]\nname = \"a\"\nH = 0.4\n", "acc.toml:6:5", "relative to each row"},
      {"[acuracy]\n", "acc.toml:1:2", "unknown key 'acuracy'"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string e = error_of(c.text);
    EXPECT_TRUE(test::starts_with(e, c.where + ": ")) << e;
    EXPECT_TRUE(test::contains(e, c.what)) << e;
  }
}

}  // namespace
}  // namespace dem
