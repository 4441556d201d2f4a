// Hard-case specs (experiments/hard/<name>.toml): which scenario, what verdict it expects, how long its
// short form (ctest -L hard) and long form (make hard) run, and the scenario's parameters.
//
//   [case]    title, scenario (a name of hard/scenarios), expect = "stable" | "diagnosed" | "either",
//             steps (short form), long_steps (long form; what a step count means is the scenario's help)
//   [params]  the scenario's parameters (shear3d hard --list shows them with defaults); others are errors
// Every error is located (file:line:col) and is a SpecError (exit code 2).
#pragma once

#include <string>
#include <vector>

#include "hard/hard_case.hpp"

namespace dem::spec {

// `scenarios`: what the case may name (hard::scenarios(); passed in, so the spec library does not link
// the scenarios' code).
hard::CaseSpec read_hard_case(const std::string& path, const std::vector<hard::Scenario>& scenarios);

}  // namespace dem::spec
