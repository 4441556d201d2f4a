// `shear3d accuracy RESULTS/plan.json`: the accuracy-cost study's outputs from its rows' pooled ensembles
// and run files. Nothing is timed here: a row's cost is what its runs recorded (run.h5: cpu_s, wall_s,
// particle-steps; /settle: its packs' settling), so it is the cost of exactly the runs behind it.
//   accuracy.json   one row per (knob, value): cost, status (a run that went unstable is reported with
//                   the guard's diagnosis, never as a number), and per observable the ensemble mean,
//                   standard error, n and the deviation from the knob's reference with the combined error;
//                   the finite-size extrapolations, the claims, the Pareto fronts
//   ACCURACY.md     the same as tables
//   accuracy.png/.pdf  per observable |deviation| against CPU time (log-log), one symbol per knob, the front
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "analysis/line_fit.hpp"
#include "analysis/pareto.hpp"
#include "apps/batch.hpp"
#include "apps/cost_estimate.hpp"
#include "apps/json_numbers.hpp"
#include "apps/pooled_onset.hpp"
#include "core/error.hpp"
#include "core/revision.hpp"
#include "io/gnuplot.hpp"
#include "io/pdf_info.hpp"
#include "io/png_text.hpp"
#include "io/run_file.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace fs = std::filesystem;

namespace {

// What one run cost and how it ended.
struct RunRecord {
  bool done = false;
  std::string failure;     // run.failed.txt, or its pack's failure ("" if none)
  double cpu_s = NAN, wall_s = NAN, particle_steps = NAN;
  bool estimated = false;  // resumed or without cpu_s: the cost from its particle-steps and measured rate
  std::string pack_id;
  double pack_cpu_s = NAN;
  bool shared = false;     // its run.h5 is hard-linked into another results tree (reused, not run here)
};

std::string first_line(const std::string& s) {
  const auto end = s.find('\n');
  return end == std::string::npos ? s : s.substr(0, end);
}

RunRecord read_record(const nlohmann::json& run, const fs::path& R) {
  RunRecord r;
  // This tree's runs and packs, wherever the plan was made (as pool and target find them).
  const fs::path dir = R / "runs" / run.at("id").get<std::string>();
  r.pack_id = run.value("pack_id", "");
  if (fs::exists(dir / "run.h5")) {
    const io::RunFileData d = io::read_run_file(dir / "run.h5");
    const auto cfg = nlohmann::json::parse(d.config_json);
    const double dt = cfg.at("dt").get<double>();
    // A run averaging to a target error averaged as long as it needed (/target), not average_time.
    const double averaged = d.target.observable.empty() ? cfg.at("average_time").get<double>() : d.target.averaged_time;
    const double steps = std::round(cfg.at("transient_time").get<double>() / dt) + std::round(averaged / dt);
    r.particle_steps = steps * static_cast<double>(d.packing.mobile + d.packing.frozen);
    r.done = true;
    if (d.resumed_from_step >= 0 || !std::isfinite(d.cpu_s)) {
      r.estimated = true;
      r.wall_s = r.cpu_s = d.particle_steps_per_s > 0 ? r.particle_steps / d.particle_steps_per_s : NAN;
    } else {
      r.wall_s = d.wall_s, r.cpu_s = d.cpu_s * static_cast<double>(std::max<std::int64_t>(1, d.processes));
    }
    r.pack_cpu_s = d.settle_cpu_s;
    r.shared = fs::hard_link_count(dir / "run.h5") > 1;
  } else if (fs::exists(dir / "run.failed.txt")) {
    r.failure = first_line(io::read_text(dir / "run.failed.txt"));
  } else if (!r.pack_id.empty() && fs::exists(R / "packs" / (r.pack_id + ".h5.failed.txt"))) {
    r.failure = "settling its pack: " + first_line(io::read_text(R / "packs" / (r.pack_id + ".h5.failed.txt")));
  }
  return r;
}

struct Value {
  // sem: the realisations' spread, sd/sqrt(n); error: the one used, sem floored at within/sqrt(n) (two
  // realisations can agree by chance far better than their own time noise allows; NaN with n < 2).
  double mean = NAN, sem = NAN, within = NAN, error = NAN;
  double n = 0;
  std::vector<std::string> runs;  // the run ids behind it (for nested comparisons)
  double sd = NAN;
};

void set_error(Value& v) {
  v.error = v.n >= 2 && std::isfinite(v.sem) ? std::max(v.sem, std::isfinite(v.within) ? v.within / std::sqrt(v.n) : 0.0) : NAN;
}

// The observable of a row from its ensembles (the one at the observable's height, or H* over its sweep).
Value observable_of(const nlohmann::json& row, const nlohmann::json& obs, const fs::path& R, const nlohmann::json& heights) {
  Value v;
  auto ensemble_path = [&](const std::string& label) { return R / "ensemble" / (label + ".json"); };
  if (obs.at("sweep").get<bool>()) {
    if (!row.at("sweep").get<bool>()) return v;
    std::vector<nlohmann::json> docs;
    for (const auto& e : row.at("ensembles")) {
      const fs::path p = ensemble_path(e.at("label").get<std::string>());
      if (!fs::exists(p)) return v;  // the whole sweep, or no H*
      docs.push_back(nlohmann::json::parse(io::read_text(p)));
    }
    std::vector<SweepPoint> sweep;
    std::size_t k = 0;
    for (const auto& e : row.at("ensembles")) sweep.push_back({&docs[k++], e.at("H_over_Rs").get<double>()});
    const auto onset = pooled_onset(sweep, static_cast<std::size_t>(row.at("realisations").get<int>()));
    v.mean = onset.h_star.mean, v.sem = onset.h_star.sem, v.within = onset.h_star.within, v.n = static_cast<double>(onset.h_star.n);
    v.sd = onset.h_star.sd;
    set_error(v);
    for (const auto& e : row.at("ensembles"))
      for (const auto& h : heights)
        if (h.at("label") == e.at("label"))
          for (const auto& id : h.at("runs")) v.runs.push_back(id.get<std::string>());
    return v;
  }
  const double want = obs.at("H_over_Rs").get<double>();
  for (const auto& e : row.at("ensembles")) {
    if (std::fabs(e.at("H_over_Rs").get<double>() - want) > 1e-9) continue;
    const std::string label = e.at("label").get<std::string>();
    const fs::path p = ensemble_path(label);
    if (!fs::exists(p)) return v;
    const auto j = nlohmann::json::parse(io::read_text(p));
    const std::string name = obs.at("name").get<std::string>();
    if (!j.at("numbers").contains(name))
      throw InputError(obs.value("where", std::string("accuracy spec")) + ": '" + name + "' is no pooled number of the ensembles (" +
                       [&] {
                         std::string names;
                         for (const auto& [k, _] : j.at("numbers").items()) names += (names.empty() ? "" : ", ") + k;
                         return names + ", or H_star_over_Rs)";
                       }());
    const auto& q = j.at("numbers").at(name);
    v.mean = number_or_nan(q.at("mean")), v.sem = number_or_nan(q.at("sem")), v.within = number_or_nan(q.at("within"));
    v.sd = number_or_nan(q.at("sd"));
    v.n = number_or_nan(q.at("n"));
    set_error(v);
    for (const auto& id : j.at("runs")) v.runs.push_back(id.at("id").get<std::string>());
    return v;
  }
  return v;
}


// The deviation of `v` from the reference and its error. Independent realisations: the errors add in
// quadrature. The same runs: exactly 0. A row whose runs are the reference's first n (the realisations
// knob): var(mean_n - mean_N) = s^2 (1/n - 1/N), with the reference's spread s.
std::pair<double, double> deviation(const Value& v, const Value& ref) {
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

std::string pm(double x, double e, int digits = 3) {
  if (!std::isfinite(x)) return "—";
  // "± ?": no error (one realisation with a value: no spread)
  return std::isfinite(e) ? fmt::format("{:.{}f} ± {:.{}f}", x, digits, e, digits) : fmt::format("{:.{}f} ± ?", x, digits);
}

std::string escape_gnuplot(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '\'' ? std::string("''") : c == '_' ? std::string("\\\\_") : std::string(1, c);
  return out;
}

// Display names of the observables (gnuplot enhanced text and Markdown).
std::pair<std::string, std::string> display(const std::string& name) {
  static const std::map<std::string, std::pair<std::string, std::string>> names = {
      {"R_c_over_Rs", {"R_c / R_s", "R_c/R_s"}},          {"W_over_Rs", {"W / R_s", "W/R_s"}},
      {"omega0_over_Omega", {"{/Symbol w}_0 / {/Symbol W}", "ω₀/Ω"}}, {"a", {"a", "a"}},
      {"sigma_over_Rs", {"{/Symbol s} / R_s", "σ/R_s"}},   {"H_star_over_Rs", {"H* / R_s", "H*/R_s"}},
      {"amplitude", {"A", "A"}},                          {"R_c_max_shear_over_Rs", {"R_c (max shear) / R_s", "R_c(max shear)/R_s"}},
      {"H_measured_over_Rs", {"H_m / R_s", "H_m/R_s"}}};
  const auto it = names.find(name);
  return it == names.end() ? std::pair{escape_gnuplot(name), name} : it->second;
}

}  // namespace

int accuracy_command(const std::string& plan_path) {
  const auto plan = nlohmann::json::parse(io::read_text(plan_path));
  if (plan.value("kind", "") != "accuracy") throw InputError(plan_path + ": not the plan of an accuracy study (shear3d plan --study ...)");
  const fs::path R = fs::path(plan_path).parent_path();
  const auto& observables = plan.at("observables");
  const auto& heights = plan.at("heights");

  std::map<std::string, RunRecord> records;
  for (const auto& run : plan.at("runs")) records[run.at("id").get<std::string>()] = read_record(run, R);

  // The whole study: its distinct runs and packs as recorded, and the part other results trees share.
  nlohmann::json study = {{"runs", records.size()}};
  {
    double cpu = 0, wall = 0, steps = 0, shared_cpu = 0, pack_cpu = 0;
    std::size_t done = 0, shared = 0, packs_unknown = 0;
    std::set<std::string> packs;
    for (const auto& [id, r] : records) {
      if (!r.done) continue;
      ++done, cpu += r.cpu_s, wall += r.wall_s, steps += r.particle_steps;
      if (r.shared) ++shared, shared_cpu += r.cpu_s;
      if (!r.pack_id.empty() && packs.insert(r.pack_id).second) {
        if (std::isfinite(r.pack_cpu_s)) pack_cpu += r.pack_cpu_s;
        else ++packs_unknown;
      }
    }
    study.update({{"runs_done", done}, {"cpu_s", finite_or_null(cpu)}, {"wall_s", finite_or_null(wall)},
                  {"particle_steps", finite_or_null(steps)}, {"runs_shared_with_other_trees", shared},
                  {"cpu_s_shared_with_other_trees", finite_or_null(shared_cpu)}, {"packs", packs.size()},
                  {"pack_cpu_s", finite_or_null(pack_cpu)}, {"packs_cost_unknown", packs_unknown}});
  }

  // Per row: status, cost, the observables.
  struct Row {
    const nlohmann::json* knob;
    const nlohmann::json* spec;
    std::string status, diagnosis;
    double cpu_s = 0, wall_s = 0, pack_cpu_s = 0, particle_steps = 0;
    bool estimated = false, pack_cost_known = true;
    std::size_t runs = 0, done = 0;
    std::vector<Value> values;
    // The runs at the observables' own heights (0.4 and 0.9 R_s, say), without the rest of a sweep that
    // only H* needs: what a row's headline numbers cost, so that rows with and without a sweep compare.
    double headline_cpu_s = 0;
    // What observable q cost: the whole row for a sweep observable (H*), the headline runs otherwise.
    double cost_s(const nlohmann::json& obs) const { return obs.at("sweep").get<bool>() ? cpu_s : headline_cpu_s; }
  };
  std::set<std::string> headline_labels;  // the plan's heights (ensemble labels) some observable reads
  for (const auto& h : heights)
    for (const auto& o : observables)
      if (!o.at("sweep").get<bool>() && std::fabs(h.at("H_over_Rs").get<double>() - o.at("H_over_Rs").get<double>()) < 1e-9)
        headline_labels.insert(h.at("label").get<std::string>());
  std::set<std::string> headline_runs;
  for (const auto& h : heights)
    if (headline_labels.count(h.at("label").get<std::string>()))
      for (const auto& id : h.at("runs")) headline_runs.insert(id.get<std::string>());
  std::vector<Row> rows;
  for (const auto& knob : plan.at("knobs"))
    for (const auto& rs : knob.at("rows")) {
      Row row{&knob, &rs, "ok", "", 0, 0, 0, 0, false, true, 0, 0, {}, 0};
      std::set<std::string> packs;
      for (const auto& id : rs.at("runs")) {
        const RunRecord& r = records.at(id.get<std::string>());
        ++row.runs;
        if (r.done) {
          ++row.done;
          row.cpu_s += r.cpu_s, row.wall_s += r.wall_s, row.particle_steps += r.particle_steps;
          if (headline_runs.count(id.get<std::string>())) row.headline_cpu_s += r.cpu_s;
          row.estimated |= r.estimated;
          if (!r.pack_id.empty() && packs.insert(r.pack_id).second) {
            if (std::isfinite(r.pack_cpu_s)) row.pack_cpu_s += r.pack_cpu_s;
            else row.pack_cost_known = false;
          }
        } else if (!r.failure.empty()) {
          // "unstable": the stability guard stopped it; "failed": anything else (a pack that did not settle)
          const bool unstable = r.failure.find("became unstable") != std::string::npos;
          if (unstable && row.status != "unstable") row.status = "unstable", row.diagnosis = r.failure;
          else if (row.status == "ok" || row.status == "incomplete") row.status = "failed", row.diagnosis = r.failure;
        } else if (row.status == "ok") {
          row.status = "incomplete";
        }
      }
      // Runs done but not pooled yet (the ensembles come after the runs): no numbers yet, not "none".
      if (row.status == "ok")
        for (const auto& e : rs.at("ensembles"))
          if (!fs::exists(R / "ensemble" / (e.at("label").get<std::string>() + ".json"))) row.status = "incomplete";
      for (const auto& o : observables) row.values.push_back(row.status == "ok" ? observable_of(rs, o, R, heights) : Value{});
      rows.push_back(std::move(row));
    }

  // Deviations from each knob's reference row.
  const std::size_t nobs = observables.size();
  // The row a row's observable is judged against: the knob's reference, or for H* (a sweep observable)
  // its sweep reference, the most careful row with a sweep (the same row unless the spec names another).
  auto row_marked = [&](const Row& r, const char* key) -> const Row* {
    for (const auto& o : rows)
      if (o.knob == r.knob && o.spec->value(key, o.spec->at("reference").get<bool>())) return &o;
    return nullptr;
  };
  auto reference_of = [&](const Row& r, const nlohmann::json& obs) {
    return row_marked(r, obs.at("sweep").get<bool>() ? "sweep_reference" : "reference");
  };
  nlohmann::json out_rows = nlohmann::json::array();
  std::vector<std::vector<double>> dev(rows.size(), std::vector<double>(nobs, NAN)), err = dev;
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
      const Row* ref = reference_of(r, observables[q]);
      if (ref && ok && ref->status == "ok") {
        const auto [d, e] = deviation(v, ref->values[q]);
        dev[i][q] = d, err[i][q] = e;
        o["deviation"] = finite_or_null(d);
        o["deviation_err"] = finite_or_null(e);
      } else {
        o["deviation"] = nullptr, o["deviation_err"] = nullptr;
      }
      j["observables"][observables[q].at("name").get<std::string>()] = o;
    }
    out_rows.push_back(j);
  }

  // The front per observable, on the cost of a row and the worst deviation its 1-sigma error allows
  // (|deviation| + error: a row that agrees with the reference by luck does not dominate).
  nlohmann::json fronts = nlohmann::json::object();
  for (std::size_t q = 0; q < nobs; ++q) {
    std::vector<double> cost, loss;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const bool ref = reference_of(rows[i], observables[q]) == &rows[i];
      cost.push_back(rows[i].status == "ok" && std::isfinite(dev[i][q]) && std::isfinite(err[i][q]) && !ref ? rows[i].cost_s(observables[q]) : NAN);
      loss.push_back(std::fabs(dev[i][q]) + err[i][q]);
    }
    nlohmann::json f = nlohmann::json::array();
    for (const std::size_t i : analysis::pareto_front(cost, loss)) {
      f.push_back(i);
      out_rows[i]["observables"][observables[q].at("name").get<std::string>()]["on_front"] = true;
    }
    fronts[observables[q].at("name").get<std::string>()] = f;
  }

  // Finite size: a + b/R_s over a knob's rows, at its extrapolate_to.
  nlohmann::json finite = nlohmann::json::array();
  for (const auto& knob : plan.at("knobs")) {
    if (!knob.at("extrapolate_to").is_number()) continue;
    const double to = knob.at("extrapolate_to").get<double>();
    nlohmann::json fk = {{"knob", knob.at("name")}, {"model", "y = a + b / R_s, weighted by the rows' standard errors"},
                         {"extrapolate_to_Rs", to}, {"observables", nlohmann::json::object()}};
    for (std::size_t q = 0; q < nobs; ++q) {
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

  // Claims: every observable of every row within the tolerance of the reference, or within 2 sigma.
  nlohmann::json claims = nlohmann::json::array();
  for (const auto& knob : plan.at("knobs")) {
    if (knob.at("claim").get<std::string>().empty()) continue;
    const double tol = knob.at("claim_tolerance").get<double>();
    bool holds = true, judged = true, undetermined = false;
    std::string detail;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].knob != &knob || rows[i].spec->at("reference").get<bool>()) continue;
      if (rows[i].status != "ok") {
        judged = false;
        detail += fmt::format("{}: {}; ", rows[i].spec->at("label").get<std::string>(), rows[i].status);
        continue;
      }
      const Row* ref = row_marked(rows[i], "reference");
      if (!ref || ref->status != "ok") {
        judged = false;
        detail += "the reference row has no numbers; ";
        break;
      }
      for (std::size_t q = 0; q < nobs; ++q) {
        const Row* ref_q = reference_of(rows[i], observables[q]);
        if (!ref_q || ref_q->status != "ok") continue;  // H* without a sweep reference: not part of the claim
        const double r = ref_q->values[q].mean, d = dev[i][q], e = err[i][q];
        if (!std::isfinite(d)) {
          // A number the reference has and this row lacks (its fits failed): nothing to compare.
          if (std::isfinite(r)) undetermined = true, detail += fmt::format("{} {}: no value; ", rows[i].spec->at("label").get<std::string>(),
                                                                          display(observables[q].at("name")).second);
          continue;
        }
        const bool within = std::fabs(d) <= tol * std::fabs(r) || std::fabs(d) <= 2.0 * e;
        if (!within && !std::isfinite(e)) {  // outside the tolerance, but with no error to judge it by
          undetermined = true;
          detail += fmt::format("{} {}: {:+.3f} ± ? ({}, no error); ", rows[i].spec->at("label").get<std::string>(),
                                display(observables[q].at("name")).second, d, r != 0.0 ? fmt::format("{:+.0f}%", 100.0 * d / r) : "of 0");
        } else if (!within) {
          holds = false;
          detail += fmt::format("{} {}: {:+.3f} ± {:.3f} ({}); ", rows[i].spec->at("label").get<std::string>(),
                                display(observables[q].at("name")).second, d, e, r != 0.0 ? fmt::format("{:+.0f}%", 100.0 * d / r) : "of 0");
        }
      }
    }
    claims.push_back({{"knob", knob.at("name")}, {"claim", knob.at("claim")}, {"tolerance", tol},
                      {"test", fmt::format("every observable of every row within {:.0f}% of the reference value, or within two combined "
                                           "standard errors", 100.0 * tol)},
                      {"verdict", !judged ? "not judged (rows missing)" : !holds ? "fails" : undetermined ? "not judged (errors missing)" : "holds"},
                      {"detail", detail}});
  }

  // The settings the front supports, per knob. Against the stated tolerance t of each observable, a row is
  // within where |deviation| + error <= t (a reference: its own error), measurably outside where
  // |deviation| - 2 error > t, and unresolved in between (its errors too large to tell). A row is
  // supported if it is within on every observable with a tolerance. Where the study cannot resolve an
  // observable, a preset may still take a row that is *consistent* with the reference: outside on none and
  // measurably different (|deviation| > 2 combined errors) on none.
  nlohmann::json supported = nlohmann::json::array();
  const nlohmann::json tolerance = plan.value("tolerance", nlohmann::json::object());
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
  if (!tolerance.empty())
    for (const auto& knob : plan.at("knobs")) {
      nlohmann::json within = nlohmann::json::array(), unresolved = nlohmann::json::object(),
                     outside = nlohmann::json::object(), different = nlohmann::json::object(),
                     consistent = nlohmann::json::array();
      const Row* cheapest = nullptr;
      const Row* cheapest_consistent = nullptr;
      const Row* base = nullptr;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        if (r.knob != &knob) continue;
        if (!base && holds_base(r)) base = &r;
        if (r.status != "ok") continue;
        nlohmann::json open = nlohmann::json::array(), out = nlohmann::json::array(), apart = nlohmann::json::array();
        for (std::size_t q = 0; q < nobs; ++q) {
          const std::string name = observables[q].at("name").get<std::string>();
          if (!tolerance.contains(name)) continue;
          // H* comes from a row's sweep: a row without one does not measure it (not unresolved).
          if (name == "H_star_over_Rs" && !r.spec->at("sweep").get<bool>()) continue;
          const double tol = tolerance.at(name).get<double>();
          const bool ref = reference_of(r, observables[q]) == &r;
          const double dev_q = ref ? 0.0 : std::fabs(dev[i][q]), err_q = ref ? rows[i].values[q].error : err[i][q];
          if (std::isfinite(dev_q) && std::isfinite(err_q) && dev_q > 2.0 * err_q) apart.push_back(display(name).second);
          if (!std::isfinite(dev_q) || !std::isfinite(err_q)) open.push_back(display(name).second);
          else if (dev_q - 2.0 * err_q > tol) out.push_back(display(name).second);
          else if (dev_q + err_q > tol) open.push_back(display(name).second);
        }
        const std::string label = r.spec->at("label").get<std::string>();
        if (!out.empty()) outside[label] = out;
        if (!apart.empty()) different[label] = apart;
        if (out.empty() && apart.empty()) {
          consistent.push_back(label);
          if (!cheapest_consistent || r.headline_cpu_s < cheapest_consistent->headline_cpu_s) cheapest_consistent = &r;
        }
        if (out.empty() && !open.empty()) unresolved[label] = open;
        if (out.empty() && open.empty()) {
          within.push_back(label);
          if (!cheapest || r.headline_cpu_s < cheapest->headline_cpu_s) cheapest = &r;
        }
      }
      auto name_of = [](const Row* r) { return r ? nlohmann::json(r->spec->at("label")) : nlohmann::json(); };
      supported.push_back({{"knob", knob.at("name")}, {"within", within}, {"unresolved", unresolved}, {"outside", outside},
                           {"different", different}, {"consistent", consistent}, {"cheapest", name_of(cheapest)},
                           {"cheapest_consistent", name_of(cheapest_consistent)}, {"base", name_of(base)}});
    }

  // What refining each knob buys: from the base preset's row to the knob's reference, the worst error a
  // row's 1-sigma allows (|deviation| + the row's own error; the reference: its own error) falls by
  // `gain`, in units of the stated tolerance, for `extra` CPU hours (the two rows' recorded costs). The
  // knob buying the most accuracy per CPU hour is the one with the largest gain / extra over the
  // observables; a gain within the errors (|deviation| < 2 combined errors) buys nothing measurable.
  nlohmann::json refinement = nlohmann::json::array();
  // The best measurable gain per CPU hour, and the best of all (also those within the errors).
  const Row *best_row = nullptr, *any_row = nullptr;
  double best_rate = -1, any_rate = -1;
  std::string best_knob, best_obs, any_knob, any_obs;
  for (const auto& k : supported) {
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
    for (std::size_t q = 0; q < nobs; ++q) {
      const std::string name = observables[q].at("name").get<std::string>();
      if (!tolerance.contains(name)) continue;
      const double tol = tolerance.at(name).get<double>();
      const double gain = (std::fabs(dev[base_i][q]) + base->values[q].error - ref->values[q].error) / tol;
      const bool measurable = std::fabs(dev[base_i][q]) >= 2.0 * err[base_i][q];
      if (!std::isfinite(gain)) continue;
      const double extra_q = (ref->cost_s(observables[q]) - base->cost_s(observables[q])) / 3600.0;  // H*: the sweeps'
      per[name] = {{"gain_in_tolerances", gain}, {"measurable", measurable}, {"extra_cpu_h", finite_or_null(extra_q)},
                   {"gain_per_cpu_hour", extra_q > 0 ? nlohmann::json(gain / extra_q) : nlohmann::json()}};
      if (measurable && extra_q > 0 && gain / extra_q > best_rate) best_rate = gain / extra_q, best_row = ref, best_knob = k.at("knob"), best_obs = name;
      if (extra_q > 0 && gain / extra_q > any_rate) any_rate = gain / extra_q, any_row = ref, any_knob = k.at("knob"), any_obs = name;
    }
    refinement.push_back({{"knob", k.at("knob")}, {"from", k.at("base")}, {"to", ref->spec->at("label")},
                          {"extra_cpu_h", finite_or_null(extra_h)}, {"observables", per}});
  }
  const nlohmann::json best_any = any_row ? nlohmann::json{{"knob", any_knob}, {"observable", any_obs}, {"gain_per_cpu_hour", any_rate}}
                                          : nlohmann::json();
  const nlohmann::json best = best_row ? nlohmann::json{{"knob", best_knob}, {"observable", best_obs}, {"gain_per_cpu_hour", best_rate}}
                                       : nlohmann::json();

  // The presets the plot marks: measured rates turn their particle-steps into CPU time.
  std::vector<double> rates;
  for (const auto& r : rows)
    if (r.status == "ok" && r.cpu_s > 0) rates.push_back(r.particle_steps / r.cpu_s);
  std::sort(rates.begin(), rates.end());
  const double rate = rates.empty() ? NAN : rates[rates.size() / 2];
  nlohmann::json marks = nlohmann::json::array();
  for (const auto& m : plan.at("preset_marks"))
    marks.push_back({{"name", m.at("name")}, {"realisations", m.at("realisations")}, {"split_radius", m.at("split_radius")},
                     {"estimated_cpu_s", finite_or_null(m.at("estimated_particle_steps").get<double>() / rate)},
                     {"estimated_sweep_cpu_s", finite_or_null(m.value("estimated_sweep_particle_steps", NAN) / rate)}});

  std::size_t complete = 0, unstable = 0, failed = 0;
  for (const auto& r : rows) complete += r.status == "ok", unstable += r.status == "unstable", failed += r.status == "failed";
  nlohmann::json out = {{"title", plan.at("title")}, {"spec", plan.at("spec")}, {"base", plan.at("base")},
                        {"code_revision", code_revision()}, {"observables", observables},
                        {"reference", "each knob's rows are judged against its own reference row (the most careful value affordable "
                                      "here), all other knobs at the base preset"},
                        {"median_particle_steps_per_cpu_s", finite_or_null(rate)}, {"rows", out_rows}, {"fronts", fronts},
                        {"front_loss", "|deviation| + its error"}, {"finite_size", finite}, {"claims", claims}, {"presets", marks},
                        {"tolerance", tolerance}, {"supported", supported}, {"study", study},
                        {"refinement", refinement}, {"most_accuracy_per_cpu_hour", best},
                        {"most_accuracy_per_cpu_hour_any", best_any}};
  io::write_text_atomically(R / "accuracy.json", out.dump(1) + "\n");

  // ACCURACY.md
  std::string md = fmt::format("# {}\n\nGenerated by `shear3d accuracy` ({}) from `{}` (base preset `{}`); every number is the mean "
                               "over a row's realisations ± its standard error (their spread, floored at the mean within-run error / √n), Δ its deviation from the knob's "
                               "reference row (⋆) ± the combined error. CPU time: the row's runs at the observables' heights as recorded "
                               "in their run.h5 (packs' settling apart); a row with a sweep (for H*) costs the sweep's in all.\n\n",
                               plan.at("title").get<std::string>(), code_revision(), plan.at("spec").get<std::string>(),
                               plan.at("base").get<std::string>());
  {
    auto hours = [](const nlohmann::json& x) { return x.is_number() ? fmt::format("{:.2f}", x.get<double>() / 3600.0) : std::string("?"); };
    md += fmt::format("The whole study: {} of {} distinct runs done, {} CPU h as recorded ({} CPU h of them, {} runs, shared with other "
                      "results trees and reused, not run here), plus {} packs settling for {} CPU h{}.\n\n",
                      study.at("runs_done").get<std::size_t>(), study.at("runs").get<std::size_t>(), hours(study.at("cpu_s")),
                      hours(study.at("cpu_s_shared_with_other_trees")), study.at("runs_shared_with_other_trees").get<std::size_t>(),
                      study.at("packs").get<std::size_t>(), hours(study.at("pack_cpu_s")),
                      study.at("packs_cost_unknown").get<std::size_t>() ? fmt::format(" ({} of unknown cost)", study.at("packs_cost_unknown").get<std::size_t>()) : "");
  }
  md += "| knob | value | n | CPU min | ";
  for (const auto& o : observables) md += display(o.at("name")).second + " (Δ) | ";
  md += "\n|---|---|---|---|";
  for (std::size_t q = 0; q < nobs; ++q) md += "---|";
  md += "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    md += fmt::format("| {} | {}{} | {} | {} | ", r.knob->at("name").get<std::string>(), r.spec->at("label").get<std::string>(),
                      r.spec->at("reference").get<bool>()                    ? " ⋆"
                      : r.spec->value("sweep_reference", false)              ? " (⋆ for H*)"
                                                                             : "",
                      r.spec->at("realisations").get<int>(),
                      r.status != "ok"            ? r.status
                      : !std::isfinite(r.cpu_s)   ? std::string("?")
                      : r.spec->at("sweep").get<bool>() ? fmt::format("{:.3g}{} (sweep {:.3g})", r.headline_cpu_s / 60.0, r.estimated ? "~" : "", r.cpu_s / 60.0)
                                                  : fmt::format("{:.3g}{}", r.cpu_s / 60.0, r.estimated ? "~" : ""));
    for (std::size_t q = 0; q < nobs; ++q) {
      const Value& v = r.values[q];
      if (r.status != "ok") md += "— | ";
      else if (!std::isfinite(v.mean)) md += "— | ";
      else if (reference_of(r, observables[q]) == &r) md += pm(v.mean, v.error) + " | ";
      else md += pm(v.mean, v.error) + " (" + (std::isfinite(dev[i][q]) ? (dev[i][q] >= 0 ? "+" : "") + pm(dev[i][q], err[i][q]) : "—") + ") | ";
    }
    md += "\n";
  }
  md += "\n`~`: a resumed run's cost, from its particle-steps at its measured rate. `—`: no value (no sweep for H*, or a fit that failed). "
        "`± ?`: no error (a single realisation with a value).\n";
  std::string failures;
  for (const auto& r : rows)
    if (r.status != "ok")
      failures += fmt::format("- {} = {}: **{}**{}\n", r.knob->at("name").get<std::string>(), r.spec->at("label").get<std::string>(), r.status,
                              r.diagnosis.empty() ? " (runs or their pooling still to make: repeat `make accuracy` to resume)" : ": " + r.diagnosis);
  if (!failures.empty()) md += "\n## Rows without numbers\n\n" + failures;
  if (!finite.empty()) {
    md += "\n## Finite size\n\n";
    for (const auto& fk : finite) {
      md += fmt::format("Knob `{}`: {}; extrapolated to R_s = {:g} d.\n\n| observable | a (R_s → ∞) | b | points | χ²/dof | at R_s = {:g} d | the paper | ours − paper |\n|---|---|---|---|---|---|---|---|\n",
                        fk.at("knob").get<std::string>(), fk.at("model").get<std::string>(), fk.at("extrapolate_to_Rs").get<double>(),
                        fk.at("extrapolate_to_Rs").get<double>());
      for (const auto& o : observables) {
        const std::string name = o.at("name").get<std::string>();
        const auto& f = fk.at("observables").at(name);
        if (!f.at("value").is_number()) {
          md += fmt::format("| {} | — | — | {} | — | — | — | — |\n", display(name).second, f.at("points").get<int>());
          continue;
        }
        const bool paper = f.contains("paper");
        md += fmt::format("| {} | {} | {} | {} | {} | **{}** | {} | {} |\n", display(name).second, pm(f.at("a"), f.at("a_err")), pm(f.at("b"), f.at("b_err")),
                          f.at("points").get<int>(), f.at("chi2_per_dof").is_number() ? fmt::format("{:.2f}{}", f.at("chi2_per_dof").get<double>(), f.at("errors_scaled").get<bool>() ? " (errors scaled)" : "") : "— (2 points)",
                          pm(f.at("value"), f.at("value_err")),
                          paper ? (f.at("paper_error").is_number() ? pm(f.at("paper"), f.at("paper_error"), 2) : fmt::format("{:.2f}", f.at("paper").get<double>())) : "—",
                          paper ? fmt::format("{:+.3f} ± {:.3f} ({:.1f}σ)", f.at("minus_paper").get<double>(), f.at("minus_paper_err").get<double>(),
                                              std::fabs(f.at("minus_paper").get<double>()) / f.at("minus_paper_err").get<double>())
                                : "—");
      }
      md += "\nThe paper's values (R_s = 29.2 d) are the spec's (`paper`, `paper_error`); the difference's error is ours and the paper's in quadrature.\n\n";
    }
  }
  if (!claims.empty()) {
    md += "\n## Claims\n\n| claim | test | verdict | detail |\n|---|---|---|---|\n";
    for (const auto& c : claims)
      md += fmt::format("| {} | {} | **{}** | {} |\n", c.at("claim").get<std::string>(), c.at("test").get<std::string>(),
                        c.at("verdict").get<std::string>(), c.at("detail").get<std::string>().empty() ? "—" : c.at("detail").get<std::string>());
  }
  md += "\n## Pareto fronts\n\nPer observable, the rows no other row beats on both CPU time and |Δ| + error (references excluded):\n\n";
  for (std::size_t q = 0; q < nobs; ++q) {
    md += "- " + display(observables[q].at("name")).second + ":";
    for (const auto& i : fronts[observables[q].at("name").get<std::string>()]) {
      const Row& r = rows[i.get<std::size_t>()];
      md += fmt::format(" {} = {} ({:.3g} min, |Δ| + err {:.3f});", r.knob->at("name").get<std::string>(), r.spec->at("label").get<std::string>(),
                        r.cost_s(observables[q]) / 60.0, std::fabs(dev[i.get<std::size_t>()][q]) + err[i.get<std::size_t>()][q]);
    }
    md += "\n";
  }
  if (!supported.empty()) {
    md += "\n## The settings the front supports\n\nThe stated accuracy (`tolerance` in the spec): ";
    for (const auto& [name, tol] : tolerance.items()) md += fmt::format("{} ≤ {:g}; ", display(name).second, tol.get<double>());
    md += "a row is **within** it if |Δ| + its error is, for every one of them (a reference: its own error); **outside** "
          "where |Δ| − 2 errors exceeds it (named); **unresolved** otherwise (its errors too large to tell, named). "
          "**Different**: |Δ| above two combined errors (named). Consistent with the reference: outside and different on none.\n\n"
          "| knob | base preset | within | cheapest within | unresolved (on) | outside (on) | different (on) | cheapest consistent |\n"
          "|---|---|---|---|---|---|---|---|\n";
    auto list = [](const nlohmann::json& l) {
      std::string out;
      for (const auto& x : l) out += (out.empty() ? "" : ", ") + x.get<std::string>();
      return out.empty() ? std::string("—") : out;
    };
    auto named = [&](const nlohmann::json& m) {
      std::string out;
      for (const auto& [row, on] : m.items()) out += (out.empty() ? "" : "; ") + row + " (" + list(on) + ")";
      return out.empty() ? std::string("—") : out;
    };
    auto label = [](const nlohmann::json& x) { return x.is_string() ? x.get<std::string>() : std::string("none"); };
    for (const auto& k : supported)
      md += fmt::format("| {} | {} | {} | **{}** | {} | {} | {} | **{}** |\n", k.at("knob").get<std::string>(),
                        k.at("base").is_string() ? k.at("base").get<std::string>() : "—", list(k.at("within")), label(k.at("cheapest")),
                        named(k.at("unresolved")), named(k.at("outside")), named(k.at("different")), label(k.at("cheapest_consistent")));
  }
  if (!refinement.empty()) {
    md += "\n## What refining each knob buys\n\nFrom the base preset's row to the knob's reference: the extra CPU time of the "
          "row, and per observable how far the worst error its 1σ allows (|Δ| + its own error) falls, in units of the stated "
          "tolerance (negative: the reference's own error is the larger); `(n.s.)`: |Δ| below two combined errors, nothing "
          "measurable bought.\n\n| knob | from → to | extra CPU h | ";
    std::vector<std::string> names;
    for (const auto& [name, tol] : tolerance.items()) names.push_back(name), md += display(name).second + " | ";
    md += "\n|---|---|---|";
    for (std::size_t q = 0; q < names.size(); ++q) md += "---|";
    md += "\n";
    for (const auto& r : refinement) {
      md += fmt::format("| {} | {} → {} | {} | ", r.at("knob").get<std::string>(), r.at("from").get<std::string>(), r.at("to").get<std::string>(),
                        r.at("extra_cpu_h").is_number() ? fmt::format("{:+.2f}", r.at("extra_cpu_h").get<double>()) : "?");
      for (const auto& name : names) {
        const auto& o = r.at("observables");
        md += o.contains(name) ? fmt::format("{:+.2f}{}", o.at(name).at("gain_in_tolerances").get<double>(),
                                             o.at(name).at("measurable").get<bool>() ? "" : " (n.s.)")
                               : std::string("—");
        md += " | ";
      }
      md += "\n";
    }
    md += best.is_null() ? (best_any.is_null() ? std::string("\nNo knob buys a measurable gain at these errors.\n")
                                               : fmt::format("\nNo knob buys a measurable gain at these errors; the largest gain per CPU hour, "
                                                             "within the errors: {} ({} by {:.2g} tolerances per CPU hour).\n",
                                                             best_any.at("knob").get<std::string>(),
                                                             display(best_any.at("observable").get<std::string>()).second,
                                                             best_any.at("gain_per_cpu_hour").get<double>()))
                         : fmt::format("\nMost accuracy per CPU hour: **{}** ({} by {:.2g} tolerances per CPU hour).\n",
                                       best.at("knob").get<std::string>(), display(best.at("observable").get<std::string>()).second,
                                       best.at("gain_per_cpu_hour").get<double>());
  }
  md += "\n## Presets\n\nTheir CPU time for these observables (their own realisations), from their particle-steps at the rows' median rate "
        "of " + (std::isfinite(rate) ? fmt::format("{:.3g}", rate) : std::string("?")) + " particle-steps per CPU second:\n\n";
  for (const auto& m : marks)
    md += fmt::format("- {}: R_s = {:g} d, {} realisations, {}\n", m.at("name").get<std::string>(), m.at("split_radius").get<double>(),
                      m.at("realisations").get<int>(), m.at("estimated_cpu_s").is_number() ? fmt::format("~{:.0f} CPU min", m.at("estimated_cpu_s").get<double>() / 60.0)
                                                                                             : std::string("cost unknown (no row has a measured rate)"));
  io::write_text_atomically(R / "ACCURACY.md", md);

  // The plot: one panel per observable, |deviation| against CPU time, log-log.
  const std::vector<std::string> colours = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666",
                                            "#1f78b4", "#b2182b", "#000000"};
  std::string data;  // one block per (observable, knob): cpu_min |dev| err; blocks separated for `index`
  std::vector<std::vector<int>> block(nobs);
  int nblock = 0;
  std::vector<std::string> knob_names;
  for (const auto& k : plan.at("knobs")) knob_names.push_back(k.at("name").get<std::string>());
  std::vector<double> ymin(nobs, INFINITY), ymax(nobs, 0.0);
  double xmin = INFINITY, xmax = 0;
  for (std::size_t q = 0; q < nobs; ++q) {
    for (std::size_t k = 0; k < knob_names.size(); ++k) {
      data += fmt::format("# {} {}\n", observables[q].at("name").get<std::string>(), knob_names[k]);
      int points = 0;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].knob->at("name") != knob_names[k] || !std::isfinite(dev[i][q]) || reference_of(rows[i], observables[q]) == &rows[i]) continue;
        const double x = rows[i].cost_s(observables[q]) / 60.0, y = std::fabs(dev[i][q]);
        if (!(y > 0) || !(x > 0)) continue;
        data += fmt::format("{} {} {}\n", x, y, err[i][q]);
        ymin[q] = std::min(ymin[q], y), ymax[q] = std::max(ymax[q], y + (std::isfinite(err[i][q]) ? err[i][q] : 0.0));
        xmin = std::min(xmin, x), xmax = std::max(xmax, x);
        ++points;
      }
      if (points == 0) data += "nan nan nan\n";
      data += "\n\n";
      block[q].push_back(nblock++);
    }
    data += fmt::format("# front {}\n", observables[q].at("name").get<std::string>());
    for (const auto& i : fronts[observables[q].at("name").get<std::string>()]) {
      const std::size_t r = i.get<std::size_t>();
      data += fmt::format("{} {}\n", rows[r].cost_s(observables[q]) / 60.0, std::fabs(dev[r][q]) + err[r][q]);
    }
    if (fronts[observables[q].at("name").get<std::string>()].empty()) data += "nan nan\n";
    data += "\n\n";
    ++nblock;
  }
  if (!std::isfinite(xmin)) xmin = 0.1, xmax = 10;
  // Presets within a decade of the rows are drawn at their cost (for H*: their sweep's); costlier ones are
  // named at the right edge.
  auto mark_x = [](const nlohmann::json& m, bool sweep) {
    const auto& x = m.at(sweep ? "estimated_sweep_cpu_s" : "estimated_cpu_s");
    return x.is_number() ? x.get<double>() / 60.0 : NAN;
  };
  const double row_xmax = xmax;
  for (const auto& m : marks)
    for (const bool sweep : {false, true})
      if (const double x = mark_x(m, sweep); std::isfinite(x) && x <= 10.0 * row_xmax) xmin = std::min(xmin, x), xmax = std::max(xmax, x);
  const fs::path dat = R / "accuracy.dat";
  io::write_text_atomically(dat, data);
  const int cols = nobs > 4 ? 3 : 2, lines = static_cast<int>((nobs + cols - 1) / cols);
  auto quoted = [](const std::string& t) {  // a gnuplot double-quoted string (its \n breaks the line)
    std::string out;
    for (const char c : t) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    return out;
  };
  std::string gp = fmt::format("set multiplot layout {},{} margins 0.06,0.98,0.07,0.815 spacing 0.07,0.13 title \"{}: |deviation from "
                               "the knob's reference| against CPU time\\n{{/*0.75 base preset {}; error bars: combined standard errors; "
                               "black: the Pareto front of |dev| + err; red dashed: the stated tolerance; dotted: presets at their estimated cost}}\" font ',16'\n"
                               "set logscale xy\nset grid lc rgb '#dddddd'\nset xrange [{}:{}]\nset format y '10^{{%L}}'\n"
                               "set xlabel 'CPU time of the row (core-minutes)'\n"
                               "set key horizontal maxrows 1 maxcols 12 at screen 0.5, screen 0.885 center center font ',13' samplen 1.5 width -1\n",
                               lines, cols, quoted(plan.at("title").get<std::string>()), quoted(plan.at("base").get<std::string>()),
                               xmin / 1.5, xmax * 1.5);
  for (std::size_t q = 0; q < nobs; ++q) {
    gp += fmt::format("set ylabel '|{{/Symbol D}} {}|'\nunset arrow\nunset label\n", display(observables[q].at("name")).first);
    // The stated tolerance as a dashed line, inside the y range.
    const std::string name = observables[q].at("name").get<std::string>();
    const double tol = tolerance.contains(name) ? tolerance.at(name).get<double>() : NAN;
    double lo = ymin[q] / 3.0, hi = ymax[q] * 2.0;
    if (std::isfinite(tol) && std::isfinite(ymin[q])) lo = std::min(lo, tol / 2.0), hi = std::max(hi, tol * 2.0);
    if (std::isfinite(ymin[q])) gp += fmt::format("set yrange [{}:{}]\n", lo, hi);
    else gp += "set yrange [1e-3:1]\nset label 'no deviation measured' at graph 0.5, graph 0.5 center\n";
    if (std::isfinite(tol))
      gp += fmt::format("set arrow from graph 0,first {0} to graph 1,first {0} nohead dt 2 lw 1.2 lc rgb '#cc0000'\n"
                        "set label 'tolerance {0:g}' at graph 0.02,first {1} left font ',10' tc rgb '#cc0000'\n", tol, tol * 1.15);
    int mi = 0;
    std::string beyond;
    for (const auto& m : marks) {
      const double x = mark_x(m, observables[q].at("sweep").get<bool>());
      if (!std::isfinite(x)) continue;
      if (x > xmax * 1.5) {
        beyond += fmt::format("{}{} about {:.0f}", beyond.empty() ? "" : ", ", m.at("name").get<std::string>(), x);
        continue;
      }
      // named just above the frame, clear of the data
      gp += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead dt 3 lc rgb '#888888'\nset label '{1}' at {0},graph 1 offset 0,{2} center font ',10' tc rgb '#555555'\n",
                        x, escape_gnuplot(m.at("name").get<std::string>()), 0.5 + 0.8 * (mi++ % 2));
    }
    if (!beyond.empty()) gp += fmt::format("set label 'off the axis: {} core-min' at graph 0.98, graph 0.05 right font ',10' tc rgb '#555555'\n", escape_gnuplot(beyond));
    gp += "plot ";
    for (std::size_t k = 0; k < knob_names.size(); ++k)
      gp += fmt::format("'{}' index {} using 1:2:3 with yerrorbars pt {} ps 1.1 lc rgb '{}' title '{}', ", dat.string(), block[q][k],
                        static_cast<int>(k % 13) + 1, colours[k % colours.size()], q == 0 ? escape_gnuplot(knob_names[k]) : "");
    gp += fmt::format("'{}' index {} using 1:2 with lines lw 1.5 lc rgb 'black' title '{}'\n", dat.string(), block[q].back() + 1,
                      q == 0 ? "front" : "");
  }
  gp += "unset multiplot\n";
  const fs::path png = R / "accuracy.png", pdf = R / "accuracy.pdf";
  io::run_gnuplot(R / "accuracy.gp", gp,
                  {{"pngcairo size 2000,1200 font 'Helvetica,16' linewidth 1.5", png}, {"pdfcairo size 12in,7.2in font 'Helvetica,10'", pdf}});
  io::add_png_text(png, {{"Title", plan.at("title").get<std::string>()}, {"Software", std::string("shear3d ") + code_revision()},
                         {"Source", plan.at("spec").get<std::string>()}});
  io::set_pdf_info(pdf, {{"Title", plan.at("title").get<std::string>()}, {"Creator", std::string("shear3d ") + code_revision()},
                         {"Subject", plan.at("spec").get<std::string>()}, {"Author", "shear3d"}});
  const std::size_t incomplete = rows.size() - complete - unstable - failed;
  fmt::print("accuracy: {} rows ({} with numbers, {} unstable, {} failed, {} incomplete) -> {}\n", rows.size(), complete, unstable, failed,
             incomplete, (R / "ACCURACY.md").string());
  return static_cast<int>(incomplete == 0 ? ExitCode::ok : ExitCode::failure);
}

}  // namespace dem::app
