// The hard-case catalogue (experiments/hard/*.toml), each case its own test in its short form: read,
// run in process (hard/hard_case.hpp) and judged against its expectation. The same cases through the
// binary are `shear3d hard` (tests/cli/test_cli.sh checks that path); in process they also run under the
// sanitizers without building the application.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "hard/hard_case.hpp"
#include "spec/hard_spec.hpp"

namespace dem {
namespace {

std::vector<std::string> catalogue() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(SHEAR3D_SOURCE_DIR "/experiments/hard"))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

class HardCase : public ::testing::TestWithParam<std::string> {};

TEST_P(HardCase, KeepsItsInvariant) {
  const hard::CaseSpec spec = spec::read_hard_case(GetParam(), hard::scenarios());
  const hard::Verdict v = hard::run_case(spec, false);
  std::printf("[measured] %s: %s; %ld steps, worst %.4g (limit %.4g)\n", spec.name.c_str(), v.summary.c_str(),
              v.outcome.steps, v.outcome.worst, v.outcome.limit);
  for (const auto& [name, value] : v.outcome.measured) std::printf("  %s: %.6g\n", name.c_str(), value);
  EXPECT_TRUE(v.passed) << v.summary << "\n" << v.outcome.diagnosis;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, HardCase, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

}  // namespace
}  // namespace dem
