// Error types shared by the engine and the applications, each mapped to a process exit code.
#pragma once

#include <stdexcept>
#include <string>

namespace dem {

enum class ExitCode : int { ok = 0, failure = 1, bad_input = 2, unstable = 3 };

// Invalid user input (spec values, command-line overrides): exit code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The simulation left its stable regime (NaN, runaway overlap, escaped grain): exit code 3.
// what() carries the full diagnosis (step, grains, positions, suggested remedy).
class StabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dem
