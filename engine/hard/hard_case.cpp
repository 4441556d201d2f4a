#include "hard/hard_case.hpp"

#include <chrono>
#include <stdexcept>

#include "hard/scenarios.hpp"

namespace dem::hard {

double Params::number(const std::string& name) const {
  const auto it = numbers.find(name);
  if (it == numbers.end()) throw std::logic_error("hard case: no number parameter '" + name + "'");
  return it->second;
}

const std::string& Params::word(const std::string& name) const {
  const auto it = words.find(name);
  if (it == words.end()) throw std::logic_error("hard case: no word parameter '" + name + "'");
  return it->second;
}

const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> all = {
      wedged_at_split_scenario(), sparse_split_scenario(),    tall_pack_scenario(),
      overlapping_start_scenario(), polydisperse_contacts_scenario(), driven_cell_scenario(),
      time_step_edge_scenario(),  grazing_impacts_scenario(), grains_on_axis_scenario(),
      nonfinite_injection_scenario()};
  return all;
}

const Scenario* find_scenario(const std::string& name) {
  for (const Scenario& s : scenarios())
    if (s.name == name) return &s;
  return nullptr;
}

const char* expect_name(Expect e) {
  switch (e) {
    case Expect::stable: return "stable";
    case Expect::diagnosed: return "diagnosed";
    case Expect::either: return "stable or diagnosed";
  }
  return "?";
}

Verdict run_case(const CaseSpec& spec, bool long_form) {
  const Scenario* scenario = find_scenario(spec.scenario);
  if (!scenario) throw std::logic_error("hard case " + spec.name + ": unknown scenario " + spec.scenario);
  Verdict v{spec.name, spec.title, spec.scenario, expect_name(spec.expect), long_form ? spec.long_steps : spec.steps,
            0.0, {}, false, ""};
  const auto t0 = std::chrono::steady_clock::now();
  v.outcome = scenario->run(spec.params, v.steps);
  v.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Outcome& o = v.outcome;
  const bool expectation = spec.expect == Expect::either || (spec.expect == Expect::stable) == !o.stopped;
  v.passed = o.kept && expectation;
  const std::string cause = o.diagnosis.substr(0, o.diagnosis.find('\n'));
  if (v.passed) v.summary = o.stopped ? "stopped with diagnosis" : "stable";
  else if (!expectation) v.summary = std::string("FAILED: expected ") + expect_name(spec.expect) + ", " + (o.stopped ? "stopped: " + cause : "ran to the end");
  else v.summary = std::string("FAILED: ") + (o.stopped ? "the stop does not name the cause: " + cause
                                                        : o.broken.empty() ? "invariant broken" : o.broken);
  return v;
}

}  // namespace dem::hard
