// Hard-case specs: every key read and checked, errors located (file:line:col), scenario parameters
// validated against the scenario's declaration.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "hard/hard_case.hpp"
#include "spec/cell_spec.hpp"
#include "spec/hard_spec.hpp"

namespace dem {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

const std::string kCase = R"([case]
title = "t"
scenario = "driven_cell"
expect = "stable"
steps = 10
long_steps = 20
)";

std::string error_of(const std::string& path) {
  try {
    spec::read_hard_case(path, hard::scenarios());
  } catch (const spec::SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(HardSpec, ReadsTheCaseAndFillsDefaults) {
  const auto spec = spec::read_hard_case(write("ok.toml", kCase + "[params]\nomega = 0.2\n"), hard::scenarios());
  EXPECT_EQ(spec.name, "ok");
  EXPECT_EQ(spec.expect, hard::Expect::stable);
  EXPECT_EQ(spec.steps, 10);
  EXPECT_EQ(spec.long_steps, 20);
  EXPECT_EQ(spec.params.number("omega"), 0.2);
  EXPECT_EQ(spec.params.number("mu"), 0.5);  // the scenario's default
}

TEST(HardSpec, UnknownParameterIsLocatedWithASuggestion) {
  const std::string msg = error_of(write("unknown.toml", kCase + "[params]\nomegaa = 0.2\n"));
  EXPECT_NE(msg.find("unknown.toml:8:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'omega'"), std::string::npos) << msg;
}

TEST(HardSpec, BadValuesAreLocated) {
  EXPECT_NE(error_of(write("word.toml", kCase + "[params]\nomega = \"fast\"\n")).find("word.toml:8:9"), std::string::npos);
  const std::string choice = R"([case]
title = "t"
scenario = "grazing_impacts"
expect = "stable"
steps = 10
long_steps = 10
[params]
wall = "ceiling"
)";
  EXPECT_NE(error_of(write("choice.toml", choice)).find("choice.toml:8:8"), std::string::npos);
  std::string shorter = kCase;
  shorter.replace(shorter.find("long_steps = 20"), 15, "long_steps = 5");
  EXPECT_NE(error_of(write("shorter.toml", shorter)).find("cannot be shorter"), std::string::npos);
  std::string scenario = kCase;
  scenario.replace(scenario.find("driven_cell"), 11, "driven_cel");
  EXPECT_NE(error_of(write("scenario.toml", scenario)).find("did you mean 'driven_cell'"), std::string::npos);
  EXPECT_NE(error_of(write("nocase.toml", "[params]\n")).find("needs a [case]"), std::string::npos);
}

}  // namespace
}  // namespace dem
