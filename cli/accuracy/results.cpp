#include "cli/accuracy/results.hpp"

#include <algorithm>

#include "analysis/line_fit.hpp"
#include "analysis/pareto.hpp"
#include "cli/accuracy/judgement.hpp"
#include "cli/accuracy/knob_verdicts.hpp"
#include "pipeline/json_numbers.hpp"
#include "core/revision.hpp"

namespace dem::app::accuracy {

namespace {

// Per row: status, cost, and per observable its value and deviation from the reference (into res.dev, res.err).
nlohmann::json judge_rows(const nlohmann::json& observables, Results& res) {
  const auto& rows = res.rows;
  const std::size_t nobs = observables.size();
  nlohmann::json out_rows = nlohmann::json::array();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double reals = r.spec->at("realisations").get<int>();
    nlohmann::json j = {{"knob", r.knob->at("name")}, {"knob_title", r.knob->at("title")}, {"value", r.spec->at("label")},
                        {"overrides", r.spec->at("overrides")}, {"preset", r.spec->at("preset")}, {"reference", r.spec->at("reference")},
                        {"realisations", reals}, {"split_radius", r.spec->at("split_radius")}, {"runs", r.runs}, {"runs_done", r.done},
                        {"status", r.status}, {"diagnosis", r.diagnosis.empty() ? nlohmann::json() : nlohmann::json(r.diagnosis)}};
    const bool ok = r.status == "ok";
    j["cpu_s"] = ok ? finite_or_null(r.cpu_s) : nlohmann::json();
    j["headline_cpu_s"] = ok ? finite_or_null(r.headline_cpu_s) : nlohmann::json();
    j["wall_s"] = ok ? finite_or_null(r.wall_s) : nlohmann::json();
    j["cpu_s_per_realisation"] = ok ? finite_or_null(r.cpu_s / reals) : nlohmann::json();
    j["wall_s_per_realisation"] = ok ? finite_or_null(r.wall_s / reals) : nlohmann::json();
    j["pack_cpu_s"] = ok && r.pack_cost_known ? finite_or_null(r.pack_cpu_s) : nlohmann::json();
    j["particle_steps"] = ok ? finite_or_null(r.particle_steps) : nlohmann::json();
    j["cost_estimated_from_rate"] = r.estimated;
    j["observables"] = nlohmann::json::object();
    for (std::size_t q = 0; q < nobs; ++q) {
      const Value& v = r.values[q];
      nlohmann::json o = {{"mean", finite_or_null(v.mean)}, {"sem", finite_or_null(v.sem)}, {"error", finite_or_null(v.error)},
                          {"n", v.n}, {"within", finite_or_null(v.within)}};
      const Row* ref = reference_of(rows, r, observables[q]);
      if (ref && ok && ref->status == "ok") {
        const auto [d, e] = deviation(v, ref->values[q]);
        res.dev[i][q] = d, res.err[i][q] = e;
        o["deviation"] = finite_or_null(d);
        o["deviation_err"] = finite_or_null(e);
      } else {
        o["deviation"] = nullptr, o["deviation_err"] = nullptr;
      }
      j["observables"][observables[q].at("name").get<std::string>()] = o;
    }
    out_rows.push_back(j);
  }
  return out_rows;
}

// The front per observable, on the cost of a row and the worst deviation its 1-sigma error allows
// (|deviation| + error: a row that agrees with the reference by luck does not dominate). Marks the rows
// on it in res.rows_json.
nlohmann::json fronts_of(const nlohmann::json& observables, Results& res) {
  const auto& rows = res.rows;
  nlohmann::json fronts = nlohmann::json::object();
  for (std::size_t q = 0; q < observables.size(); ++q) {
    std::vector<double> cost, loss;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const bool ref = reference_of(rows, rows[i], observables[q]) == &rows[i];
      cost.push_back(rows[i].status == "ok" && std::isfinite(res.dev[i][q]) && std::isfinite(res.err[i][q]) && !ref
                         ? rows[i].cost_s(observables[q])
                         : NAN);
      loss.push_back(std::fabs(res.dev[i][q]) + res.err[i][q]);
    }
    nlohmann::json f = nlohmann::json::array();
    for (const std::size_t i : analysis::pareto_front(cost, loss)) {
      f.push_back(i);
      res.rows_json[i]["observables"][observables[q].at("name").get<std::string>()]["on_front"] = true;
    }
    fronts[observables[q].at("name").get<std::string>()] = f;
  }
  return fronts;
}

// Finite size: a + b/R_s over a knob's rows, at its extrapolate_to.
nlohmann::json finite_size_of(const nlohmann::json& plan, const std::vector<Row>& rows) {
  const auto& observables = plan.at("observables");
  nlohmann::json finite = nlohmann::json::array();
  for (const auto& knob : plan.at("knobs")) {
    if (!knob.at("extrapolate_to").is_number()) continue;
    const double to = knob.at("extrapolate_to").get<double>();
    nlohmann::json fk = {{"knob", knob.at("name")}, {"model", "y = a + b / R_s, weighted by the rows' standard errors"},
                         {"extrapolate_to_Rs", to}, {"observables", nlohmann::json::object()}};
    for (std::size_t q = 0; q < observables.size(); ++q) {
      std::vector<double> x, y, e;
      for (const auto& r : rows)
        if (r.knob == &knob && r.status == "ok") {
          x.push_back(1.0 / r.spec->at("split_radius").get<double>());
          y.push_back(r.values[q].mean), e.push_back(r.values[q].error);
        }
      const auto fit = analysis::fit_line(x, y, e);
      nlohmann::json fj = fit.ok ? nlohmann::json{{"a", fit.a}, {"a_err", fit.a_err}, {"b", fit.b}, {"b_err", fit.b_err}, {"points", fit.points},
                                                  {"chi2_per_dof", finite_or_null(fit.chi2_per_dof)}, {"errors_scaled", fit.scaled},
                                                  {"value", fit.at(1.0 / to)}, {"value_err", fit.error_at(1.0 / to)}}
                                 : nlohmann::json{{"points", fit.points}, {"value", nullptr}};
      // Against the paper's value, where the spec gives one: the difference and its error (ours and the
      // paper's in quadrature), in units of that error.
      const auto& o = observables[q];
      if (fit.ok && o.contains("paper") && o.at("paper").is_number()) {
        const double p = o.at("paper").get<double>(), pe = o.at("paper_error").is_number() ? o.at("paper_error").get<double>() : 0.0;
        const double d = fit.at(1.0 / to) - p, e = std::hypot(fit.error_at(1.0 / to), pe);
        fj["paper"] = p, fj["paper_error"] = finite_or_null(pe > 0 ? pe : NAN), fj["minus_paper"] = d, fj["minus_paper_err"] = e;
      }
      fk["observables"][o.at("name").get<std::string>()] = fj;
    }
    finite.push_back(fk);
  }
  return finite;
}

// The presets the plot marks: measured rates turn their particle-steps into CPU time (sets res.rate).
nlohmann::json preset_marks(const nlohmann::json& plan, Results& res) {
  std::vector<double> rates;
  for (const auto& r : res.rows)
    if (r.status == "ok" && r.cpu_s > 0) rates.push_back(r.particle_steps / r.cpu_s);
  std::sort(rates.begin(), rates.end());
  const double rate = res.rate = rates.empty() ? NAN : rates[rates.size() / 2];
  nlohmann::json marks = nlohmann::json::array();
  for (const auto& m : plan.at("preset_marks"))
    marks.push_back({{"name", m.at("name")}, {"realisations", m.at("realisations")}, {"split_radius", m.at("split_radius")},
                     {"estimated_cpu_s", finite_or_null(m.at("estimated_particle_steps").get<double>() / rate)},
                     {"estimated_sweep_cpu_s", finite_or_null(m.value("estimated_sweep_particle_steps", NAN) / rate)}});
  return marks;
}

}  // namespace

Results judge_study(const nlohmann::json& plan, std::vector<Row> rows, nlohmann::json study) {
  Results res;
  res.rows = std::move(rows);
  res.study = std::move(study);
  const auto& observables = plan.at("observables");
  res.dev.assign(res.rows.size(), std::vector<double>(observables.size(), NAN));
  res.err = res.dev;
  res.rows_json = judge_rows(observables, res);
  res.fronts = fronts_of(observables, res);
  res.finite_size = finite_size_of(plan, res.rows);
  res.claims = claims_of(plan, res);
  res.tolerance = plan.value("tolerance", nlohmann::json::object());
  res.supported = supported_of(plan, res);
  set_refinement(plan, res);
  res.marks = preset_marks(plan, res);
  for (const auto& r : res.rows)
    res.complete += r.status == "ok", res.unstable += r.status == "unstable", res.failed += r.status == "failed";
  return res;
}

nlohmann::json accuracy_json(const nlohmann::json& plan, const Results& res) {
  return {{"title", plan.at("title")}, {"spec", plan.at("spec")}, {"base", plan.at("base")},
          {"code_revision", code_revision()}, {"observables", plan.at("observables")},
          {"reference", "each knob's rows are judged against its own reference row (the most careful value affordable "
                        "here), all other knobs at the base preset"},
          {"median_particle_steps_per_cpu_s", finite_or_null(res.rate)}, {"rows", res.rows_json}, {"fronts", res.fronts},
          {"front_loss", "|deviation| + its error"}, {"finite_size", res.finite_size}, {"claims", res.claims}, {"presets", res.marks},
          {"tolerance", res.tolerance}, {"supported", res.supported}, {"study", res.study},
          {"refinement", res.refinement}, {"most_accuracy_per_cpu_hour", res.best},
          {"most_accuracy_per_cpu_hour_any", res.best_any}};
}

}  // namespace dem::app::accuracy
