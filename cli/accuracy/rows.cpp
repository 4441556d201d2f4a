#include "cli/accuracy/rows.hpp"

#include <algorithm>
#include <set>

#include "pipeline/json_numbers.hpp"
#include "pipeline/pooled_onset.hpp"
#include "core/error.hpp"
#include "io/run_file_data.hpp"
#include "io/text_file.hpp"

namespace dem::app::accuracy {

namespace fs = std::filesystem;

namespace {

std::string first_line(const std::string& s) {
  const auto end = s.find('\n');
  return end == std::string::npos ? s : s.substr(0, end);
}

}  // namespace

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

std::map<std::string, RunRecord> read_records(const nlohmann::json& plan, const fs::path& R) {
  std::map<std::string, RunRecord> records;
  for (const auto& run : plan.at("runs")) records[run.at("id").get<std::string>()] = read_record(run, R);
  return records;
}

nlohmann::json study_totals(const std::map<std::string, RunRecord>& records) {
  nlohmann::json study = {{"runs", records.size()}};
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
  return study;
}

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

namespace {

// The runs of the plan's heights that some (non-sweep) observable reads: the rows' headline runs.
std::set<std::string> headline_runs_of(const nlohmann::json& plan) {
  const auto& observables = plan.at("observables");
  const auto& heights = plan.at("heights");
  std::set<std::string> headline_labels;  // the plan's heights (ensemble labels) some observable reads
  for (const auto& h : heights)
    for (const auto& o : observables)
      if (!o.at("sweep").get<bool>() && std::fabs(h.at("H_over_Rs").get<double>() - o.at("H_over_Rs").get<double>()) < 1e-9)
        headline_labels.insert(h.at("label").get<std::string>());
  std::set<std::string> headline_runs;
  for (const auto& h : heights)
    if (headline_labels.count(h.at("label").get<std::string>()))
      for (const auto& id : h.at("runs")) headline_runs.insert(id.get<std::string>());
  return headline_runs;
}

}  // namespace

std::vector<Row> read_rows(const nlohmann::json& plan, const fs::path& R, const std::map<std::string, RunRecord>& records) {
  const auto& observables = plan.at("observables");
  const auto& heights = plan.at("heights");
  const std::set<std::string> headline_runs = headline_runs_of(plan);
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
  return rows;
}

const Row* row_marked(const std::vector<Row>& rows, const Row& r, const char* key) {
  for (const auto& o : rows)
    if (o.knob == r.knob && o.spec->value(key, o.spec->at("reference").get<bool>())) return &o;
  return nullptr;
}

const Row* reference_of(const std::vector<Row>& rows, const Row& r, const nlohmann::json& obs) {
  return row_marked(rows, r, obs.at("sweep").get<bool>() ? "sweep_reference" : "reference");
}

}  // namespace dem::app::accuracy
