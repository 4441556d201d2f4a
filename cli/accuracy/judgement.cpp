#include "cli/accuracy/judgement.hpp"

#include <fmt/core.h>

#include <algorithm>

namespace dem::app::accuracy {

Deviation deviation(const Value& v, const Value& ref) {
  if (!std::isfinite(v.mean) || !std::isfinite(ref.mean)) return {NAN, NAN};
  const double dev = v.mean - ref.mean;
  if (v.runs == ref.runs) return {0.0, 0.0};
  const bool nested = !v.runs.empty() && v.runs.size() < ref.runs.size() && std::equal(v.runs.begin(), v.runs.end(), ref.runs.begin());
  if (nested && std::isfinite(ref.sd)) {
    const double floor = std::isfinite(ref.within) ? ref.within : 0.0;
    return {dev, std::max(ref.sd, floor) * std::sqrt(1.0 / v.n - 1.0 / ref.n)};
  }
  return {dev, std::hypot(v.error, ref.error)};
}

Verdict verdict(double abs_deviation, double error, double tolerance) {
  if (!std::isfinite(abs_deviation) || !std::isfinite(error)) return Verdict::unresolved;
  if (abs_deviation - 2.0 * error > tolerance) return Verdict::outside;
  if (abs_deviation + error > tolerance) return Verdict::unresolved;
  return Verdict::within;
}

bool measurably_different(double abs_deviation, double error) {
  return std::isfinite(abs_deviation) && std::isfinite(error) && abs_deviation > 2.0 * error;
}

KnobVerdicts judge_knob(const std::vector<JudgedRow>& rows) {
  KnobVerdicts k;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const JudgedRow& r = rows[i];
    if (!r.has_numbers) continue;
    std::vector<std::string> open, out, apart;
    for (const auto& o : r.observables) {
      if (measurably_different(o.abs_deviation, o.error)) apart.push_back(o.name);
      const Verdict v = verdict(o.abs_deviation, o.error, o.tolerance);
      if (v == Verdict::outside) out.push_back(o.name);
      else if (v == Verdict::unresolved) open.push_back(o.name);
    }
    if (!out.empty()) k.outside.emplace_back(r.label, out);
    if (!apart.empty()) k.different.emplace_back(r.label, apart);
    if (out.empty() && apart.empty()) {
      k.consistent.push_back(r.label);
      if (!k.cheapest_consistent || r.cost_s < rows[*k.cheapest_consistent].cost_s) k.cheapest_consistent = i;
    }
    if (out.empty() && !open.empty()) k.unresolved.emplace_back(r.label, open);
    if (out.empty() && open.empty()) {
      k.within.push_back(r.label);
      if (!k.cheapest || r.cost_s < rows[*k.cheapest].cost_s) k.cheapest = i;
    }
  }
  return k;
}

ClaimVerdict judge_claim(const std::vector<ClaimRow>& rows, double tolerance) {
  bool holds = true, judged = true, undetermined = false;
  std::string detail;
  // "+12%" of the reference value (or "of 0")
  auto percent = [](double d, double r) { return r != 0.0 ? fmt::format("{:+.0f}%", 100.0 * d / r) : std::string("of 0"); };
  for (const auto& row : rows) {
    if (row.status != "ok") {
      judged = false;
      detail += fmt::format("{}: {}; ", row.label, row.status);
      continue;
    }
    if (!row.reference_has_numbers) {
      judged = false;
      detail += "the reference row has no numbers; ";
      break;
    }
    for (const auto& o : row.observables) {
      if (!o.compared) continue;
      const double r = o.reference, d = o.deviation, e = o.error;
      if (!std::isfinite(d)) {
        // A number the reference has and this row lacks (its fits failed): nothing to compare.
        if (std::isfinite(r)) undetermined = true, detail += fmt::format("{} {}: no value; ", row.label, o.name);
        continue;
      }
      const bool within = std::fabs(d) <= tolerance * std::fabs(r) || std::fabs(d) <= 2.0 * e;
      if (!within && !std::isfinite(e)) {  // outside the tolerance, but with no error to judge it by
        undetermined = true;
        detail += fmt::format("{} {}: {:+.3f} ± ? ({}, no error); ", row.label, o.name, d, percent(d, r));
      } else if (!within) {
        holds = false;
        detail += fmt::format("{} {}: {:+.3f} ± {:.3f} ({}); ", row.label, o.name, d, e, percent(d, r));
      }
    }
  }
  return {!judged ? "not judged (rows missing)" : !holds ? "fails" : undetermined ? "not judged (errors missing)" : "holds", detail};
}

Gain refinement_gain(double base_deviation, double base_deviation_err, double base_error, double reference_error,
                     double tolerance) {
  return {(std::fabs(base_deviation) + base_error - reference_error) / tolerance,
          std::fabs(base_deviation) >= 2.0 * base_deviation_err};
}

MostAccuracy most_accuracy_per_cpu_hour(const std::vector<Purchase>& purchases) {
  MostAccuracy best;
  // Rates start at -1: a purchase losing more than a tolerance per CPU hour is never the best.
  double best_rate = -1, any_rate = -1;
  for (const auto& p : purchases) {
    if (!(p.extra_cpu_h > 0)) continue;
    const double rate = p.gain.in_tolerances / p.extra_cpu_h;
    if (p.gain.measurable && rate > best_rate) best_rate = rate, best.measurable = BestPurchase{p.knob, p.observable, rate};
    if (rate > any_rate) any_rate = rate, best.any = BestPurchase{p.knob, p.observable, rate};
  }
  return best;
}

}  // namespace dem::app::accuracy
