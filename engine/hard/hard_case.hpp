// Hard cases: scenes known to break DEM codes (a grain ground at the split, a time step past the edge,
// NaN in the state, ...), each run with the invariant it must keep. A case either stays stable with the
// invariant intact, or stops with a diagnosis that names the cause; either verdict can be the right one
// and the case says which it expects. The cases are declared in experiments/hard/*.toml (spec/hard_spec);
// a scenario is the code that builds and runs one kind of scene. No files, no specs here, except the
// scenario that checks a checkpoint on disk survives a failure.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace dem::hard {

// A scenario's parameter: a number or a word, with its default and meaning.
struct ParamDef {
  std::string name;
  bool is_text = false;
  double number = 0.0;
  std::string text;
  std::string help;
  std::vector<std::string> choices = {};  // a word's allowed values (empty: any)
};

struct Params {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> words;
  double number(const std::string& name) const;      // throws std::logic_error for an undeclared name
  const std::string& word(const std::string& name) const;
};

// What a case expects of the run.
enum class Expect {
  stable,     // must run to the end with its invariant intact
  diagnosed,  // must stop with a diagnosis (the scenario checks it names the cause)
  either,     // stable with the invariant, or stopped with a diagnosis that names the cause
};

struct Outcome {
  std::string invariant;        // what was asserted, in words
  double worst = 0.0;           // the invariant's worst value over the run
  double limit = 0.0;           // the bound it had to keep (worst <= limit, or as the invariant says)
  bool kept = false;            // the invariant held (for a stopped run: the diagnosis named the cause)
  bool stopped = false;         // the run stopped with a StabilityError (or refused the input)
  std::string diagnosis;        // the stop's message
  std::string broken;           // which part of the invariant failed, in words ("" : not said)
  long steps = 0;               // steps run
  std::vector<std::pair<std::string, double>> measured;  // further numbers worth reporting
};

struct Scenario {
  std::string name;
  std::string help;
  std::vector<ParamDef> params;
  // Runs the scene for `steps` (the case's short or long form) and judges it.
  Outcome (*run)(const Params& params, long steps);
};

// Every scenario, by name.
const std::vector<Scenario>& scenarios();
const Scenario* find_scenario(const std::string& name);

struct CaseSpec {
  std::string name;      // the file's stem
  std::string source;    // the file
  std::string title;
  std::string scenario;
  Expect expect = Expect::either;
  long steps = 0;        // short form (ctest -L hard)
  long long_steps = 0;   // long form (make hard)
  Params params;         // every parameter of the scenario: the case's values over the defaults
};

struct Verdict {
  std::string name, title, scenario, expect;
  long steps = 0;
  double wall_s = 0.0;
  Outcome outcome;
  bool passed = false;   // the outcome matches the expectation
  std::string summary;   // "stable", "stopped: <cause>", "FAILED: <why>"
};

// Runs a case in its short or long form and judges it against its expectation.
Verdict run_case(const CaseSpec& spec, bool long_form);
const char* expect_name(Expect e);

}  // namespace dem::hard
