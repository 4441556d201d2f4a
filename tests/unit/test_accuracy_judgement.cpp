// The accuracy study's judgement (apps/accuracy/judgement.hpp) on hand-computed cases: the deviation
// from the reference and its error, the within / unresolved / outside verdicts against the tolerance,
// "measurably different", a knob's lists and cheapest rows, its claim, what refining it buys and the
// most accuracy per CPU hour. Each expectation says why it is the right one.
#include <gtest/gtest.h>

#include <cmath>

#include "cli/accuracy/judgement.hpp"

namespace dem::app::accuracy {
namespace {

Value value(double mean, double error, std::vector<std::string> runs, double n = 2) {
  Value v;
  v.mean = mean, v.error = error, v.runs = std::move(runs), v.n = n;
  return v;
}

// --- the error of a row's value ---

TEST(AccuracyJudgement, ErrorIsTheSpreadFlooredAtTheWithinRunError) {
  Value v;
  v.n = 4, v.sem = 0.01, v.within = 0.06;
  set_error(v);
  EXPECT_DOUBLE_EQ(v.error, 0.03);  // within / sqrt(n) = 0.06 / 2 = 0.03 > sem 0.01: the floor wins
  v.within = 0.01;
  set_error(v);
  EXPECT_DOUBLE_EQ(v.error, 0.01);  // 0.01 / 2 = 0.005 < sem: the spread itself
  v.within = NAN;
  set_error(v);
  EXPECT_DOUBLE_EQ(v.error, 0.01);  // no within-run error: no floor
  v.n = 1;
  set_error(v);
  EXPECT_TRUE(std::isnan(v.error));  // one realisation has no spread
}

// --- the deviation from the reference ---

TEST(AccuracyJudgement, IndependentRowsAddTheirErrorsInQuadrature) {
  const Deviation d = deviation(value(1.0, 0.03, {"a", "b"}), value(0.9, 0.04, {"c", "d"}));
  EXPECT_NEAR(d.value, 0.1, 1e-15);   // 1.0 - 0.9
  EXPECT_NEAR(d.error, 0.05, 1e-15);  // sqrt(0.03^2 + 0.04^2): a 3-4-5 triangle
}

TEST(AccuracyJudgement, TheSameRunsDeviateByExactlyNothing) {
  // The reference row itself (or a row sharing all its runs): no deviation and no error, not sqrt(2) e.
  const Deviation d = deviation(value(1.0, 0.03, {"a", "b"}), value(1.0, 0.03, {"a", "b"}));
  EXPECT_EQ(d.value, 0.0);
  EXPECT_EQ(d.error, 0.0);
}

TEST(AccuracyJudgement, NestedRunsShareTheirNoise) {
  // The reference's first 2 of 4 runs: var(mean_2 - mean_4) = s^2 (1/2 - 1/4), s the reference's spread,
  // so the error is 0.2 * sqrt(1/4) = 0.1 (independent errors would overstate it).
  Value ref = value(1.0, 0.1, {"a", "b", "c", "d"}, 4);
  ref.sd = 0.2;
  const Value first_two = value(1.25, 0.2, {"a", "b"}, 2);
  Deviation d = deviation(first_two, ref);
  EXPECT_DOUBLE_EQ(d.value, 0.25);
  EXPECT_DOUBLE_EQ(d.error, 0.1);
  // The spread floored at the reference's within-run error: 0.3 * 0.5 = 0.15.
  ref.within = 0.3;
  d = deviation(first_two, ref);
  EXPECT_DOUBLE_EQ(d.error, 0.15);
  // Without the reference's spread: back to the independent errors, sqrt(0.2^2 + 0.1^2).
  ref.sd = NAN;
  d = deviation(first_two, ref);
  EXPECT_DOUBLE_EQ(d.error, std::hypot(0.2, 0.1));
  // Not the first runs (b, c): independent.
  d = deviation(value(1.25, 0.2, {"b", "c"}), value(1.0, 0.1, {"a", "b", "c", "d"}, 4));
  EXPECT_DOUBLE_EQ(d.error, std::hypot(0.2, 0.1));
}

TEST(AccuracyJudgement, NoMeanNoDeviation) {
  const Deviation d = deviation(value(NAN, NAN, {"a"}), value(1.0, 0.1, {"b"}));
  EXPECT_TRUE(std::isnan(d.value));
  EXPECT_TRUE(std::isnan(d.error));
  EXPECT_TRUE(std::isnan(deviation(value(1.0, 0.1, {"a"}), value(NAN, NAN, {"b"})).value));
}

// --- one observable against the tolerance ---

TEST(AccuracyJudgement, WithinWhenDeviationPlusErrorIsWithinTheTolerance) {
  EXPECT_EQ(verdict(0.01, 0.004, 0.02), Verdict::within);  // 0.01 + 0.004 = 0.014 <= 0.02
  EXPECT_EQ(verdict(0.0, 0.005, 0.02), Verdict::within);   // a reference: its own error 0.005 <= 0.02
  // The edge is inside: 0.25 + 0.25 = 0.5 exactly (binary fractions, no rounding).
  EXPECT_EQ(verdict(0.25, 0.25, 0.5), Verdict::within);
}

TEST(AccuracyJudgement, OutsideWhenEvenDeviationMinusTwoErrorsExceedsIt) {
  EXPECT_EQ(verdict(0.05, 0.01, 0.02), Verdict::outside);  // 0.05 - 2 * 0.01 = 0.03 > 0.02
  // At the edge it is not yet measurably outside: 1 - 2 * 0.25 = 0.5, not > 0.5 (and 1.25 > 0.5: unresolved).
  EXPECT_EQ(verdict(1.0, 0.25, 0.5), Verdict::unresolved);
}

TEST(AccuracyJudgement, UnresolvedWhenTheErrorStraddlesTheTolerance) {
  // 0.015 + 0.01 = 0.025 > 0.02 (not surely within), 0.015 - 0.02 = -0.005 <= 0.02 (not surely outside).
  EXPECT_EQ(verdict(0.015, 0.01, 0.02), Verdict::unresolved);
  // A small deviation with a large error is no better: 0.001 + 0.05 > 0.02.
  EXPECT_EQ(verdict(0.001, 0.05, 0.02), Verdict::unresolved);
  // Without an error (one realisation) or without a deviation nothing can be told.
  EXPECT_EQ(verdict(0.001, NAN, 0.02), Verdict::unresolved);
  EXPECT_EQ(verdict(NAN, 0.001, 0.02), Verdict::unresolved);
}

TEST(AccuracyJudgement, MeasurablyDifferentAboveTwoErrors) {
  EXPECT_TRUE(measurably_different(0.05, 0.02));    // 0.05 > 2 * 0.02 = 0.04
  EXPECT_FALSE(measurably_different(0.03, 0.02));   // 0.03 < 0.04: within the noise
  EXPECT_FALSE(measurably_different(0.5, 0.25));    // exactly 2 errors is not above them
  EXPECT_FALSE(measurably_different(0.05, NAN));    // no error: nothing measurable
  EXPECT_FALSE(measurably_different(NAN, 0.01));
  // Different is not outside: 0.01 > 2 * 0.004, yet 0.01 + 0.004 is within a tolerance 0.02.
  EXPECT_TRUE(measurably_different(0.01, 0.004));
  EXPECT_EQ(verdict(0.01, 0.004, 0.02), Verdict::within);
}

// --- a knob's rows ---

JudgedRow row(const std::string& label, double cost, std::vector<JudgedObservable> obs, bool has_numbers = true) {
  return {label, has_numbers, cost, std::move(obs)};
}

TEST(AccuracyJudgement, AKnobsRowsSortedByVerdict) {
  const std::vector<JudgedRow> rows = {
      row("ref", 100, {{"x", 0.0, 0.005, 0.02}}),     // 0.005 <= 0.02: within, not different: consistent
      row("cheap", 10, {{"x", 0.01, 0.004, 0.02}}),   // within (0.014), but 0.01 > 0.008: different
      row("coarse", 5, {{"x", 0.015, 0.01, 0.02}}),   // unresolved; 0.015 < 0.02: not different: consistent
      row("wrong", 1, {{"x", 0.05, 0.01, 0.02}}),     // outside (0.03 > 0.02) and different (0.05 > 0.02)
      row("broken", 0.5, {}, false),                  // no numbers: in no list, however cheap
  };
  const KnobVerdicts k = judge_knob(rows);
  EXPECT_EQ(k.within, (std::vector<std::string>{"ref", "cheap"}));
  EXPECT_EQ(k.consistent, (std::vector<std::string>{"ref", "coarse"}));
  using Named = KnobVerdicts::Named;
  EXPECT_EQ(k.unresolved, (Named{{"coarse", {"x"}}}));
  EXPECT_EQ(k.outside, (Named{{"wrong", {"x"}}}));
  EXPECT_EQ(k.different, (Named{{"cheap", {"x"}}, {"wrong", {"x"}}}));
  ASSERT_TRUE(k.cheapest && k.cheapest_consistent);
  EXPECT_EQ(*k.cheapest, 1u);             // "cheap": 10 < 100, the cheapest within
  EXPECT_EQ(*k.cheapest_consistent, 2u);  // "coarse": 5 < 100; "cheap" is different, "wrong" outside
}

TEST(AccuracyJudgement, OutsideOnOneObservableOutranksUnresolvedOnAnother) {
  // x outside, y unresolved: the row is outside (named on x only) and in neither unresolved nor within.
  const KnobVerdicts k = judge_knob({row("mixed", 1, {{"x", 0.05, 0.01, 0.02}, {"y", 0.015, 0.01, 0.02}})});
  EXPECT_EQ(k.outside, (KnobVerdicts::Named{{"mixed", {"x"}}}));
  EXPECT_TRUE(k.unresolved.empty());
  EXPECT_TRUE(k.within.empty() && k.consistent.empty());
  EXPECT_FALSE(k.cheapest || k.cheapest_consistent);
  // Within on x, unresolved on y: unresolved, named on y; still consistent (outside and different on none).
  const KnobVerdicts u = judge_knob({row("half", 1, {{"x", 0.001, 0.001, 0.02}, {"y", 0.015, 0.01, 0.02}})});
  EXPECT_EQ(u.unresolved, (KnobVerdicts::Named{{"half", {"y"}}}));
  EXPECT_EQ(u.consistent, (std::vector<std::string>{"half"}));
  EXPECT_TRUE(u.within.empty());
}

TEST(AccuracyJudgement, CheapestOfEqualCostIsTheFirst) {
  const KnobVerdicts k = judge_knob({row("a", 3, {{"x", 0.0, 0.001, 0.02}}), row("b", 3, {{"x", 0.0, 0.001, 0.02}})});
  ASSERT_TRUE(k.cheapest);
  EXPECT_EQ(*k.cheapest, 0u);  // 3 < 3 is false: "b" does not displace "a"
}

TEST(AccuracyJudgement, ARowWithoutToleratedObservablesIsWithin) {
  // No observable with a tolerance (H* of a row without a sweep is left out): nothing fails it.
  const KnobVerdicts k = judge_knob({row("no sweep", 2, {})});
  EXPECT_EQ(k.within, (std::vector<std::string>{"no sweep"}));
  EXPECT_EQ(k.consistent, (std::vector<std::string>{"no sweep"}));
}

// --- a knob's claim ---

ClaimRow claim_row(const std::string& label, std::vector<ClaimObservable> obs) { return {label, "ok", true, std::move(obs)}; }

TEST(AccuracyJudgement, ClaimHoldsWithinTheFractionOrTwoErrors) {
  // 10 % of 2.0 is 0.2: |0.15| <= 0.2 holds; |-0.3| > 0.2 but <= 2 * 0.2: within the errors, holds too.
  const ClaimVerdict v = judge_claim({claim_row("a", {{"R", true, 2.0, 0.15, 0.01}, {"W", true, 2.0, -0.3, 0.2}})}, 0.1);
  EXPECT_EQ(v.verdict, "holds");
  EXPECT_EQ(v.detail, "");
}

TEST(AccuracyJudgement, ClaimFailsOutsideBothAndSaysWhere) {
  // |0.3| > 0.2 (10 % of 2.0) and > 2 * 0.1: fails; the detail gives Δ ± e and Δ as a percentage of 2.0.
  const ClaimVerdict v = judge_claim({claim_row("a", {{"R", true, 2.0, 0.3, 0.1}})}, 0.1);
  EXPECT_EQ(v.verdict, "fails");
  EXPECT_EQ(v.detail, "a R: +0.300 ± 0.100 (+15%); ");
  // A reference value of 0 has no percentage.
  EXPECT_EQ(judge_claim({claim_row("z", {{"R", true, 0.0, -0.3, 0.1}})}, 0.1).detail, "z R: -0.300 ± 0.100 (of 0); ");
}

TEST(AccuracyJudgement, ClaimWithoutTheNumbersToJudgeIsNotJudged) {
  // Outside the fraction with no error: undetermined, not failed.
  ClaimVerdict v = judge_claim({claim_row("a", {{"R", true, 2.0, 0.3, NAN}})}, 0.1);
  EXPECT_EQ(v.verdict, "not judged (errors missing)");
  EXPECT_EQ(v.detail, "a R: +0.300 ± ? (+15%, no error); ");
  // The reference has a value, the row none (its fit failed).
  v = judge_claim({claim_row("a", {{"R", true, 2.0, NAN, NAN}})}, 0.1);
  EXPECT_EQ(v.verdict, "not judged (errors missing)");
  EXPECT_EQ(v.detail, "a R: no value; ");
  // Neither has one, or its reference has no numbers (H* without a sweep reference): not part of the claim.
  EXPECT_EQ(judge_claim({claim_row("a", {{"R", true, NAN, NAN, NAN}, {"H", false, NAN, 5.0, 0.1}})}, 0.1).verdict, "holds");
  // A row without numbers, or a reference without: rows missing, which outranks a failure.
  v = judge_claim({claim_row("a", {{"R", true, 2.0, 0.3, 0.1}}), {"b", "unstable", false, {}}}, 0.1);
  EXPECT_EQ(v.verdict, "not judged (rows missing)");
  EXPECT_EQ(v.detail, "a R: +0.300 ± 0.100 (+15%); b: unstable; ");
  v = judge_claim({{"a", "ok", false, {{"R", true, 2.0, 0.3, 0.1}}}, claim_row("b", {{"R", true, 2.0, 0.3, 0.1}})}, 0.1);
  EXPECT_EQ(v.verdict, "not judged (rows missing)");
  EXPECT_EQ(v.detail, "the reference row has no numbers; ");  // said once: no row can be judged
}

// --- what refining a knob buys ---

TEST(AccuracyJudgement, RefiningGainsTheWorstErrorInTolerances) {
  // From |Δ| + own error = 0.03 + 0.008 at the base row to the reference's own 0.002: (0.038 - 0.002) / 0.02
  // = 1.8 tolerances; |Δ| 0.03 >= 2 * 0.01: measurable (the sign of Δ does not matter).
  Gain g = refinement_gain(-0.03, 0.01, 0.008, 0.002, 0.02);
  EXPECT_NEAR(g.in_tolerances, 1.8, 1e-12);
  EXPECT_TRUE(g.measurable);
  // The base row agrees and the reference is noisier: (0 + 0.001 - 0.005) / 0.02 = -0.2, nothing measurable.
  g = refinement_gain(0.0, 0.004, 0.001, 0.005, 0.02);
  EXPECT_NEAR(g.in_tolerances, -0.2, 1e-12);
  EXPECT_FALSE(g.measurable);
  // Exactly two errors counts as measurable (>=): |0.5| >= 2 * 0.25.
  EXPECT_TRUE(refinement_gain(0.5, 0.25, 0.0, 0.0, 1.0).measurable);
}

TEST(AccuracyJudgement, MostAccuracyPerCpuHour) {
  const std::vector<Purchase> p = {
      {"size", "R", {1.8, true}, 0.5},   // 3.6 tolerances per CPU hour, measurable
      {"dt", "R", {4.0, false}, 1.0},    // 4.0, within the errors
      {"time", "R", {9.0, true}, 0.0},   // no extra cost: no rate
      {"mu", "W", {7.0, true}, -1.0},    // cheaper reference: no rate either
  };
  const MostAccuracy m = most_accuracy_per_cpu_hour(p);
  ASSERT_TRUE(m.measurable && m.any);
  EXPECT_EQ(m.measurable->knob, "size");
  EXPECT_DOUBLE_EQ(m.measurable->gain_per_cpu_hour, 3.6);
  EXPECT_EQ(m.any->knob, "dt");  // 4.0 > 3.6, measurable or not
  EXPECT_EQ(m.any->observable, "R");
  EXPECT_DOUBLE_EQ(m.any->gain_per_cpu_hour, 4.0);
  // Equal rates: the first stays.
  EXPECT_EQ(most_accuracy_per_cpu_hour({{"a", "R", {1.0, true}, 1.0}, {"b", "R", {2.0, true}, 2.0}}).measurable->knob, "a");
  // Nothing measurable; and a loss of more than a tolerance per CPU hour is never the best.
  const MostAccuracy none = most_accuracy_per_cpu_hour({{"a", "R", {1.0, false}, 1.0}, {"b", "R", {-3.0, true}, 1.0}});
  EXPECT_FALSE(none.measurable);
  ASSERT_TRUE(none.any);
  EXPECT_EQ(none.any->knob, "a");
  EXPECT_FALSE(most_accuracy_per_cpu_hour({}).any);
}

}  // namespace
}  // namespace dem::app::accuracy
