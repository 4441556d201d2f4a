// How the rows of the accuracy study compare with their knob's reference: deviations, the verdicts
// against the stated tolerance, a knob's claim, and what refining a knob buys. Plain functions on plain
// numbers (no JSON, no files): every verdict can be checked by hand (tests/unit/test_accuracy_judgement.cpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/accuracy/value.hpp"

namespace dem::app::accuracy {

// A row's deviation from the reference and its error (NaN where either has no mean).
struct Deviation {
  double value = NAN, error = NAN;
};
// Independent realisations: the errors add in quadrature. The same runs: exactly 0. A row whose runs are
// the reference's first n (the realisations knob): var(mean_n - mean_N) = s^2 (1/n - 1/N), with the
// reference's spread s.
Deviation deviation(const Value& v, const Value& ref);

// One observable against its stated tolerance t, from |deviation| d and its error e (for the reference
// row itself: d = 0 and its own error):
//   within      d + e <= t         (the worst its 1 sigma allows is within)
//   outside     d - 2 e > t        (measurably outside)
//   unresolved  in between, or without d or e (its errors too large to tell)
enum class Verdict { within, unresolved, outside };
Verdict verdict(double abs_deviation, double error, double tolerance);
// Measurably different from the reference: d > 2 e (false without d or e).
bool measurably_different(double abs_deviation, double error);

// One observable of a row as its knob's verdicts see it.
struct JudgedObservable {
  std::string name;            // as the verdicts name it
  double abs_deviation = NAN;  // 0 for the reference row itself
  double error = NAN;          // the combined error (the reference: its own)
  double tolerance = NAN;
};
struct JudgedRow {
  std::string label;
  bool has_numbers = false;  // rows without numbers (unstable, failed, incomplete) are in no list
  double cost_s = NAN;       // what "cheapest" compares
  std::vector<JudgedObservable> observables;  // those with a tolerance that the row measures
};
// A knob's rows sorted by verdict, in row order.
struct KnobVerdicts {
  using Named = std::vector<std::pair<std::string, std::vector<std::string>>>;  // row label, its observables
  std::vector<std::string> within;      // within on every observable
  std::vector<std::string> consistent;  // outside on none and measurably different on none
  Named unresolved;                     // outside on none, unresolved on these
  Named outside, different;
  std::optional<std::size_t> cheapest, cheapest_consistent;  // indices into the rows (first of equal cost)
};
KnobVerdicts judge_knob(const std::vector<JudgedRow>& rows);

// A knob's claim ("X changes little"): every observable of every non-reference row within `tolerance`
// (a fraction) of the reference value, or within two combined errors.
struct ClaimObservable {
  std::string name;
  bool compared = false;  // false: its reference has no numbers (H* without a sweep reference), not part of the claim
  double reference = NAN, deviation = NAN, error = NAN;  // the reference mean, the signed deviation, its error
};
struct ClaimRow {
  std::string label, status;  // status "ok": with numbers
  bool reference_has_numbers = false;
  std::vector<ClaimObservable> observables;
};
struct ClaimVerdict {
  std::string verdict;  // holds, fails, not judged (rows missing), not judged (errors missing)
  std::string detail;   // the rows and observables behind it
};
ClaimVerdict judge_claim(const std::vector<ClaimRow>& rows, double tolerance);

// What refining a knob buys on one observable, from the base preset's row to the knob's reference: the
// worst error a row's 1 sigma allows (|deviation| + its own error; the reference: its own error) falls by
// `in_tolerances` stated tolerances (negative: the reference's own error is the larger). Measurable:
// |deviation| of the base row at least two combined errors.
struct Gain {
  double in_tolerances = NAN;
  bool measurable = false;
};
Gain refinement_gain(double base_deviation, double base_deviation_err, double base_error, double reference_error,
                     double tolerance);

// The knob buying the most accuracy per CPU hour: the largest gain / extra CPU hours over every knob and
// observable (extra > 0 only; the first of equal rates).
struct Purchase {
  std::string knob, observable;
  Gain gain;
  double extra_cpu_h = NAN;
};
struct BestPurchase {
  std::string knob, observable;
  double gain_per_cpu_hour = NAN;
};
struct MostAccuracy {
  std::optional<BestPurchase> measurable;  // among the measurable gains
  std::optional<BestPurchase> any;         // among all, also those within the errors
};
MostAccuracy most_accuracy_per_cpu_hour(const std::vector<Purchase>& purchases);

}  // namespace dem::app::accuracy
