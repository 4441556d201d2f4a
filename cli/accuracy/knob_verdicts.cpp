#include "cli/accuracy/knob_verdicts.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <set>
#include <string>

#include "cli/accuracy/judgement.hpp"
#include "cli/accuracy/names.hpp"
#include "pipeline/json_numbers.hpp"

namespace dem::app::accuracy {

nlohmann::json claims_of(const nlohmann::json& plan, const Results& res) {
  const auto& rows = res.rows;
  const auto& observables = plan.at("observables");
  nlohmann::json claims = nlohmann::json::array();
  for (const auto& knob : plan.at("knobs")) {
    if (knob.at("claim").get<std::string>().empty()) continue;
    const double tol = knob.at("claim_tolerance").get<double>();
    std::vector<ClaimRow> judged;  // the knob's rows but its reference
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].knob != &knob || rows[i].spec->at("reference").get<bool>()) continue;
      ClaimRow c{rows[i].spec->at("label").get<std::string>(), rows[i].status, false, {}};
      if (rows[i].status == "ok") {
        const Row* ref = row_marked(rows, rows[i], "reference");
        c.reference_has_numbers = ref && ref->status == "ok";
        for (std::size_t q = 0; q < observables.size(); ++q) {
          const Row* ref_q = reference_of(rows, rows[i], observables[q]);
          const bool compared = ref_q && ref_q->status == "ok";
          c.observables.push_back({display(observables[q].at("name")).second, compared,
                                   compared ? ref_q->values[q].mean : NAN, res.dev[i][q], res.err[i][q]});
        }
      }
      judged.push_back(std::move(c));
    }
    const ClaimVerdict v = judge_claim(judged, tol);
    claims.push_back({{"knob", knob.at("name")}, {"claim", knob.at("claim")}, {"tolerance", tol},
                      {"test", fmt::format("every observable of every row within {:.0f}% of the reference value, or within two combined "
                                           "standard errors", 100.0 * tol)},
                      {"verdict", v.verdict}, {"detail", v.detail}});
  }
  return claims;
}

nlohmann::json supported_of(const nlohmann::json& plan, const Results& res) {
  // Against the stated tolerance t of each observable (judge_knob): a row is supported if it is within on
  // every observable with a tolerance. Where the study cannot resolve an observable, a preset may still
  // take a row that is *consistent* with the reference.
  const auto& rows = res.rows;
  const auto& observables = plan.at("observables");
  const nlohmann::json& tolerance = res.tolerance;
  nlohmann::json supported = nlohmann::json::array();
  // The base preset's row of a knob: the one that holds the runs of a row without overrides.
  std::set<std::string> base_runs;
  for (const auto& r : rows)
    if (base_runs.empty() && r.spec->at("overrides").empty() && r.spec->at("preset").get<std::string>().empty())
      for (const auto& id : r.spec->at("runs")) base_runs.insert(id.get<std::string>());
  auto holds_base = [&](const Row& r) {
    if (base_runs.empty()) return false;
    std::set<std::string> ids;
    for (const auto& id : r.spec->at("runs")) ids.insert(id.get<std::string>());
    return std::includes(ids.begin(), ids.end(), base_runs.begin(), base_runs.end());
  };
  if (tolerance.empty()) return supported;
  for (const auto& knob : plan.at("knobs")) {
    std::vector<JudgedRow> judged;  // the knob's rows
    const Row* base = nullptr;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      if (r.knob != &knob) continue;
      if (!base && holds_base(r)) base = &r;
      JudgedRow j{r.spec->at("label").get<std::string>(), r.status == "ok", r.headline_cpu_s, {}};
      for (std::size_t q = 0; j.has_numbers && q < observables.size(); ++q) {
        const std::string name = observables[q].at("name").get<std::string>();
        if (!tolerance.contains(name)) continue;
        // H* comes from a row's sweep: a row without one does not measure it (not unresolved).
        if (name == "H_star_over_Rs" && !r.spec->at("sweep").get<bool>()) continue;
        const bool ref = reference_of(rows, r, observables[q]) == &r;  // the reference: its own error
        j.observables.push_back({display(name).second, ref ? 0.0 : std::fabs(res.dev[i][q]), ref ? r.values[q].error : res.err[i][q],
                                 tolerance.at(name).get<double>()});
      }
      judged.push_back(std::move(j));
    }
    const KnobVerdicts v = judge_knob(judged);
    nlohmann::json unresolved = nlohmann::json::object(), outside = nlohmann::json::object(), different = nlohmann::json::object();
    for (const auto& [label, on] : v.unresolved) unresolved[label] = on;
    for (const auto& [label, on] : v.outside) outside[label] = on;
    for (const auto& [label, on] : v.different) different[label] = on;
    auto label_of = [&](const std::optional<std::size_t>& i) { return i ? nlohmann::json(judged[*i].label) : nlohmann::json(); };
    supported.push_back({{"knob", knob.at("name")}, {"within", v.within}, {"unresolved", unresolved}, {"outside", outside},
                         {"different", different}, {"consistent", v.consistent}, {"cheapest", label_of(v.cheapest)},
                         {"cheapest_consistent", label_of(v.cheapest_consistent)},
                         {"base", base ? nlohmann::json(base->spec->at("label")) : nlohmann::json()}});
  }
  return supported;
}

void set_refinement(const nlohmann::json& plan, Results& res) {
  // From the base preset's row to the knob's reference, for `extra` CPU hours (the two rows' recorded costs).
  const auto& rows = res.rows;
  const auto& observables = plan.at("observables");
  const nlohmann::json& tolerance = res.tolerance;
  nlohmann::json refinement = nlohmann::json::array();
  std::vector<Purchase> purchases;
  for (const auto& k : res.supported) {
    const Row *base = nullptr, *ref = nullptr;
    std::size_t base_i = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].knob->at("name") != k.at("knob")) continue;
      if (rows[i].spec->at("reference").get<bool>()) ref = &rows[i];
      if (k.at("base").is_string() && rows[i].spec->at("label") == k.at("base")) base = &rows[i], base_i = i;
    }
    if (!base || !ref || base == ref || base->status != "ok" || ref->status != "ok") continue;
    const double extra_h = (ref->headline_cpu_s - base->headline_cpu_s) / 3600.0;  // the headline runs'
    nlohmann::json per = nlohmann::json::object();
    for (std::size_t q = 0; q < observables.size(); ++q) {
      const std::string name = observables[q].at("name").get<std::string>();
      if (!tolerance.contains(name)) continue;
      const Gain gain = refinement_gain(res.dev[base_i][q], res.err[base_i][q], base->values[q].error, ref->values[q].error,
                                        tolerance.at(name).get<double>());
      if (!std::isfinite(gain.in_tolerances)) continue;
      const double extra_q = (ref->cost_s(observables[q]) - base->cost_s(observables[q])) / 3600.0;  // H*: the sweeps'
      per[name] = {{"gain_in_tolerances", gain.in_tolerances}, {"measurable", gain.measurable}, {"extra_cpu_h", finite_or_null(extra_q)},
                   {"gain_per_cpu_hour", extra_q > 0 ? nlohmann::json(gain.in_tolerances / extra_q) : nlohmann::json()}};
      purchases.push_back({k.at("knob").get<std::string>(), name, gain, extra_q});
    }
    refinement.push_back({{"knob", k.at("knob")}, {"from", k.at("base")}, {"to", ref->spec->at("label")},
                          {"extra_cpu_h", finite_or_null(extra_h)}, {"observables", per}});
  }
  res.refinement = refinement;
  const MostAccuracy most = most_accuracy_per_cpu_hour(purchases);
  auto json_of = [](const std::optional<BestPurchase>& b) {
    return b ? nlohmann::json{{"knob", b->knob}, {"observable", b->observable}, {"gain_per_cpu_hour", b->gain_per_cpu_hour}} : nlohmann::json();
  };
  res.best = json_of(most.measurable);
  res.best_any = json_of(most.any);
}

}  // namespace dem::app::accuracy
