// The accuracy-cost study spec (experiments/accuracy/<preset>.toml): knobs varied one at a time from a
// base preset, each value a row of runs at the observables' heights, every row judged against its knob's
// most careful value. Only the spec's shape is read here; the rows' cell specs are resolved (and so
// validated) where the study is planned, and their errors located at the row's value.
//
//   [accuracy]   title, base (a preset name), realisations (of every row), presets (marked on the plot),
//                tolerance = { observable = largest |deviation| + error, ... } (the accuracy asked for)
//   [[observable]]  name (a pooled number of the ensembles, or "H_star_over_Rs"), H ("0.4R_s"; not for H*),
//                paper, paper_error (the paper's value, compared with the finite-size extrapolation)
//   [[knob]]     name, title, key (what a plain value sets), values = [v, ..., or { value, label, set,
//                preset }], reference (a value or label), sweep (values or labels whose rows run
//                every height of the base sweep, for H*), sweep_reference (the row H* is judged against
//                when the reference has no sweep; one of sweep), extrapolate_to (R_s in d: the finite-size fit
//                a + b/R_s), claim + claim_tolerance (a paper's statement the rows judge)
#pragma once

#include <string>
#include <vector>

namespace dem::spec {

struct AccuracyRowSpec {
  std::string label;                   // "R_s = 6", "Hooke normal law"
  std::vector<std::string> overrides;  // key=value, applied over the base (and the row's preset)
  std::string preset;                  // an extra preset layer for this row ("" none)
  bool sweep = false;                  // runs every height of its sweep (H* is measured)
  bool reference = false;              // the knob's most careful value: the others are judged against it
  bool sweep_reference = false;        // the row H* is judged against (the reference, or the knob's sweep_reference)
  std::string where;                   // file:line:col of the value (errors of its overrides point here)
};

struct AccuracyKnob {
  std::string name, title;
  std::vector<AccuracyRowSpec> rows;
  double extrapolate_to = 0.0;   // > 0: fit each observable as a + b / R_s over the rows, extrapolate to this R_s (d)
  std::string claim;             // a statement of the paper the rows test ("" none)
  double claim_tolerance = 0.0;  // the claim holds if every observable of every row stays within this fraction of
                                 // the reference value, or within two combined standard errors of it
};

struct AccuracyObservable {
  std::string name;
  bool sweep = false;       // H_star_over_Rs: from a row's whole sweep
  double h_over_rs = 0.0;   // otherwise the height, relative to each row's own R_s
  std::string h_text;       // as written ("0.4R_s")
  double paper = 0.0, paper_error = 0.0;  // the paper's value at its R_s (0: none; error 0: not given)
  bool has_paper = false;
  std::string where;
};

struct AccuracySpec {
  std::string source, title, base;
  int realisations = 3;
  std::vector<std::string> presets;
  // The accuracy a preset states: observable -> the largest |deviation| + its error it accepts. Per knob,
  // the cheapest row within it for every observable is the setting the front supports.
  std::vector<std::pair<std::string, double>> tolerance;
  std::vector<AccuracyObservable> observables;
  std::vector<AccuracyKnob> knobs;
};

// Errors are SpecError "file:line:col: message"; unknown keys and sections are errors.
AccuracySpec parse_accuracy_spec(const std::string& text, const std::string& name);
AccuracySpec load_accuracy_spec(const std::string& path);

}  // namespace dem::spec
