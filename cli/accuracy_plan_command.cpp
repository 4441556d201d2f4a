// `shear3d plan EXPERIMENTS --study experiments/accuracy/<preset>.toml`: the accuracy-cost study as a
// batch makefile. Every row of every knob is a small study of its own (the base preset, the row's preset
// layer and overrides, the observables' heights or the whole sweep, accuracy.realisations packs); its runs
// join one graph, named by run id, so a run two rows share (the default setting is a row of every knob)
// is made once, and a run another results tree already holds (--reuse results/default) is linked.
// Writes RESULTS/plan.json (runs, the ensembles to pool, the rows) and RESULTS/plan.mk.
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <map>
#include <set>

#include "cli/batch.hpp"
#include "cli/cost_estimate.hpp"
#include "pipeline/figure_numbers.hpp"
#include "cli/plan_rules.hpp"
#include "core/error.hpp"
#include "io/text_file.hpp"
#include "spec/accuracy_spec.hpp"
#include "spec/study.hpp"

namespace dem::app {

namespace fs = std::filesystem;

namespace {

std::string exact(double x) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

// A run of the graph, with the words that make it (those of the first row that needs it).
struct GraphRun {
  spec::StudyRun run;
  std::string run_args, pack_args;  // spec words after the subcommand
  double split_radius = 0.0;
};

}  // namespace

int accuracy_plan_command(const PlanArgs& a) {
  const spec::AccuracySpec acc = spec::load_accuracy_spec(a.study);
  const fs::path exp(a.experiments);
  const std::string stem = fs::path(a.study).stem().string();
  const fs::path R = a.results.empty() ? fs::path("results") / (stem == "default" ? "accuracy" : "accuracy-" + stem) : fs::path(a.results);
  for (const std::string& p : {R.string(), fs::absolute(a.experiments).string()}) require_make_safe(p);
  const std::string cell = (exp / "cell.toml").string();
  std::vector<std::string> base_layers;
  if (fs::is_regular_file(exp / "sweep.toml")) base_layers.push_back((exp / "sweep.toml").string());
  base_layers.push_back(preset_path(a.experiments, acc.base));

  for (const auto& o : acc.observables)
    if (!o.sweep && !figure_number(o.name)) {
      std::string names;
      for (const auto& q : figure_numbers()) names += std::string(names.empty() ? "" : ", ") + q.name;
      throw spec::SpecError(o.where + ": observable '" + o.name + "' is no pooled number (" + names + ", or H_star_over_Rs)");
    }
  std::map<std::string, GraphRun> graph;  // by run id
  std::vector<std::string> graph_order;
  nlohmann::json heights = nlohmann::json::array(), knobs = nlohmann::json::array();
  std::vector<std::string> labels_taken;
  std::string pool_rules;
  auto run_dir = [&](const std::string& id) { return (R / "runs" / id).string(); };
  auto pack_path = [&](const std::string& id) { return (R / "packs" / (id + ".h5")).string(); };

  for (const std::string& name : a.knobs)
    if (std::none_of(acc.knobs.begin(), acc.knobs.end(), [&](const auto& k) { return k.name == name; })) {
      std::string names;
      for (const auto& k : acc.knobs) names += std::string(names.empty() ? "" : ", ") + k.name;
      throw InputError("--knob " + name + ": " + a.study + " has no such knob (" + names + ")");
    }
  for (const auto& knob : acc.knobs) {
    if (!a.knobs.empty() && std::find(a.knobs.begin(), a.knobs.end(), knob.name) == a.knobs.end()) continue;
    nlohmann::json kj = {{"name", knob.name}, {"title", knob.title}, {"rows", nlohmann::json::array()},
                         {"extrapolate_to", knob.extrapolate_to > 0 ? nlohmann::json(knob.extrapolate_to) : nlohmann::json()},
                         {"claim", knob.claim}, {"claim_tolerance", knob.claim_tolerance}};
    for (std::size_t ri = 0; ri < knob.rows.size(); ++ri) {
      const auto& row = knob.rows[ri];
      std::vector<std::string> layers = base_layers;
      if (!row.preset.empty()) layers.push_back(preset_path(a.experiments, row.preset));
      std::vector<std::string> overrides = a.overrides;
      overrides.push_back("study.realisations=" + std::to_string(acc.realisations));
      overrides.insert(overrides.end(), row.overrides.begin(), row.overrides.end());
      // The row's heights: the observables' (relative to its own R_s, as the spec resolves "xR_s"), and
      // for a sweep row every height of its sweep as well.
      spec::Study study;
      try {
        const spec::ResolvedSpec first = spec::load_cell_spec(cell, overrides, layers);
        const double rs = first.config.split_radius;
        std::vector<double> hs = row.sweep ? first.sweep_heights : std::vector<double>{};
        for (const auto& o : acc.observables)
          if (!o.sweep && std::find(hs.begin(), hs.end(), o.h_over_rs * rs) == hs.end()) hs.push_back(o.h_over_rs * rs);
        std::sort(hs.begin(), hs.end());
        std::string list = "sweep.fill_heights=[";
        for (std::size_t i = 0; i < hs.size(); ++i) list += (i ? ", " : "") + exact(hs[i]);
        spec::StudyInputs in{cell, layers, overrides, {}, {}};
        in.overrides.push_back(list + "]");
        study = spec::plan_study(in);
      } catch (const spec::SpecError& e) {
        throw spec::SpecError(row.where + ": knob '" + knob.name + "', value '" + row.label + "': " + e.what());
      }
      const double rs = study.base.config.split_radius;
      nlohmann::json rj = {{"label", row.label}, {"overrides", row.overrides}, {"preset", row.preset}, {"reference", row.reference},
                           {"sweep", row.sweep}, {"sweep_reference", row.sweep_reference}, {"where", row.where}, {"realisations", study.realisations},
                           {"split_radius", rs}, {"runs", nlohmann::json::array()}, {"ensembles", nlohmann::json::array()}};
      double steps = 0.0;
      for (const auto& r : study.runs) {
        rj["runs"].push_back(r.run_id);
        steps += estimate_cost(r.config).driven_particle_steps;
        if (graph.count(r.run_id)) continue;
        GraphRun g{r, "", "", rs};
        // The run's words: the row's layers and overrides (without the row's height list), its H and seed.
        std::vector<std::string> words = overrides;
        words.push_back(r.fill_height_set);
        if (r.realisation > 0) words.push_back(r.seed_set);
        g.run_args = sh(cell) + spec_words(layers, words);
        std::vector<std::string> pack_words = overrides;
        if (r.realisation > 0) pack_words.push_back(r.seed_set);
        g.pack_args = sh(cell) + spec_words(layers, pack_words);
        graph.emplace(r.run_id, g);
        graph_order.push_back(r.run_id);
      }
      rj["estimated_particle_steps"] = steps;
      for (std::size_t i = 0; i < study.base.sweep_heights.size(); ++i) {
        const double h = study.base.sweep_heights[i];
        const std::string prefix = knob.name + "-" + std::to_string(ri) + "-";
        std::string label = prefix + ensemble_label(h, rs, {});
        for (int k = 2; std::find(labels_taken.begin(), labels_taken.end(), label) != labels_taken.end(); ++k)
          label = prefix + ensemble_label(h, rs, {}) + "-" + std::to_string(k);
        labels_taken.push_back(label);
        nlohmann::json ids = nlohmann::json::array();
        std::vector<std::string> dirs;
        for (const std::size_t k : study.runs_at(i)) ids.push_back(study.runs[k].run_id), dirs.push_back(run_dir(study.runs[k].run_id));
        const std::string file = (R / "ensemble" / (label + ".json")).string();
        heights.push_back({{"label", label}, {"H", h}, {"H_over_Rs", h / rs}, {"split_radius", rs}, {"runs", ids},
                           {"ensemble", "ensemble/" + label + ".json"}});
        rj["ensembles"].push_back({{"H_over_Rs", h / rs}, {"label", label}});
        pool_rules += pool_rule(file, (R / "plan.json").string(), dirs, label);
      }
      kj["rows"].push_back(rj);
    }
    knobs.push_back(kj);
  }

  // Link what other trees already hold, then write the graph: the costliest runs first (with make -j the
  // longest start early), then their analyses and the pooled ensembles.
  std::set<std::string> packs;
  std::size_t linked = 0, done = 0;
  for (const auto& id : graph_order) {
    const auto& g = graph.at(id);
    const bool had = fs::exists(run_dir(id) + "/run.h5");
    const bool have = link_finished_run(run_dir(id), a.reuse);
    linked += have && !had;
    done += have;
    if (!have && g.run.uses_pack) link_finished_pack(pack_path(g.run.pack_id), a.reuse);
  }
  std::vector<std::string> order = graph_order;
  std::stable_sort(order.begin(), order.end(), [&](const std::string& x, const std::string& y) {
    return estimate_cost(graph.at(x).run.config).driven_particle_steps > estimate_cost(graph.at(y).run.config).driven_particle_steps;
  });
  std::string mk = fmt::format(
      "# Generated by `shear3d plan --study {}`: do not edit. `make accuracy` regenerates it.\n"
      "# packs -> runs (RESULTS/runs/<run id>) -> analysis.json -> one ensemble per row and height -> accuracy.\n"
      "SHEAR3D ?= {}\nLAUNCH ?=\n\n",
      a.study, a.shear3d);
  std::string all_runs, all_packs, ensembles;
  for (const auto& id : order) all_runs += " " + run_dir(id) + "/run.h5";
  for (const auto& h : heights) ensembles += " " + (R / h.at("ensemble").get<std::string>()).string();
  for (const auto& id : order) {
    const auto& g = graph.at(id);
    if (g.run.uses_pack && packs.insert(g.run.pack_id).second) {
      all_packs += " " + pack_path(g.run.pack_id);
      mk += pack_rule(pack_path(g.run.pack_id), g.pack_args, g.run.pack_id);
    }
  }
  mk += ".PHONY: all runs packs ensembles accuracy list-runs\nall: accuracy\nruns:" + all_runs + "\npacks:" + all_packs +
        "\nensembles:" + ensembles + "\nlist-runs:\n\t@printf '%s\\n'" + all_runs + "\n\n";
  for (const auto& id : order) {
    const auto& g = graph.at(id);
    const bool needs_pack = g.run.uses_pack && !fs::exists(run_dir(id) + "/run.h5");
    mk += run_rule(run_dir(id), pack_path(g.run.pack_id), needs_pack, g.run_args, id, (R / "packs").string(),
                   fmt::format("R_s={:g} H={:.2f}R_s r{} {}", g.split_radius, g.run.fill_height / g.split_radius, g.run.realisation,
                               id.substr(0, 8)));
    mk += analysis_rule(run_dir(id));
  }
  mk += pool_rules;
  // The table and plot are made from whatever the rows have: a row whose runs went unstable is reported
  // with the guard's diagnosis, so this target does not wait on every ensemble (make accuracy runs it
  // after the graph, -k).
  mk += fmt::format("accuracy:\n\t$(SHEAR3D) accuracy {}\n", (R / "plan.json").string());

  nlohmann::json top = {{"kind", "accuracy"}, {"spec", a.study}, {"title", acc.title}, {"base", acc.base}, {"results", R.string()},
                        {"realisations", acc.realisations}, {"presets", acc.presets}, {"reuse", a.reuse}};
  top["tolerance"] = nlohmann::json::object();
  for (const auto& [obs, tol] : acc.tolerance) top["tolerance"][obs] = tol;
  top["observables"] = nlohmann::json::array();
  for (const auto& o : acc.observables)
    top["observables"].push_back({{"name", o.name}, {"sweep", o.sweep}, {"H_over_Rs", o.sweep ? nlohmann::json() : nlohmann::json(o.h_over_rs)},
                                  {"where", o.where}, {"paper", o.has_paper ? nlohmann::json(o.paper) : nlohmann::json()},
                                  {"paper_error", o.has_paper && o.paper_error > 0 ? nlohmann::json(o.paper_error) : nlohmann::json()}});
  top["runs"] = nlohmann::json::array();
  for (const auto& id : graph_order) {
    const auto& r = graph.at(id).run;
    top["runs"].push_back({{"id", id}, {"H", r.fill_height}, {"H_over_Rs", r.fill_height / graph.at(id).split_radius},
                           {"realisation", r.realisation}, {"seed", r.seed}, {"dir", run_dir(id)},
                           {"pack", r.uses_pack ? pack_path(r.pack_id) : ""}, {"pack_id", r.uses_pack ? r.pack_id : ""},
                           {"estimated_particle_steps", estimate_cost(r.config).driven_particle_steps}});
  }
  top["heights"] = heights;
  top["knobs"] = knobs;
  // The presets the plot marks: each one's estimated driven particle-steps for the observables' heights
  // (its own realisations), so that its cost sits on the rows' axis.
  top["preset_marks"] = nlohmann::json::array();
  for (const auto& name : acc.presets) {
    std::vector<std::string> layers = {base_layers.front(), preset_path(a.experiments, name)};
    const spec::ResolvedSpec p = spec::load_cell_spec(cell, a.overrides, layers);
    double steps = 0.0;
    std::set<double> heights_done;  // the observables' heights, each once (as the rows run them)
    for (const auto& o : acc.observables) {
      if (o.sweep || !heights_done.insert(o.h_over_rs).second) continue;
      const spec::ResolvedSpec h = spec::load_cell_spec(cell, [&] {
        auto v = a.overrides;
        v.push_back("geometry.fill_height=" + exact(o.h_over_rs * p.config.split_radius));
        return v;
      }(), layers);
      steps += estimate_cost(h.config).driven_particle_steps * p.realisations;
    }
    // and for H*, its whole sweep
    double sweep_steps = 0.0;
    for (const double H : p.sweep_heights) {
      auto v = a.overrides;
      v.push_back("geometry.fill_height=" + exact(H));
      sweep_steps += estimate_cost(spec::load_cell_spec(cell, v, layers).config).driven_particle_steps * p.realisations;
    }
    top["preset_marks"].push_back({{"name", name}, {"estimated_particle_steps", steps}, {"estimated_sweep_particle_steps", sweep_steps},
                                   {"realisations", p.realisations}, {"split_radius", p.config.split_radius}});
  }
  io::write_text_if_changed(R / "plan.json", top.dump(1) + "\n");
  io::write_text_if_changed(R / "plan.mk", mk);

  // The bill before the batch: per row, the runs still to make and their particle-steps.
  const auto speed = measured_speed(a.shear3d);
  double todo = 0.0;
  std::set<std::string> counted;
  fmt::print("plan: {} rows, {} distinct runs ({} done, {} linked from {}), {} packs -> {}\n", [&] {
    std::size_t n = 0;
    for (const auto& k : knobs) n += k.at("rows").size();
    return n;
  }(), graph.size(), done, linked, a.reuse.empty() ? "no other tree" : fmt::format("{}", fmt::join(a.reuse, ", ")), packs.size(),
             (R / "plan.mk").string());
  for (const auto& k : knobs)
    for (const auto& r : k.at("rows")) {
      double row_todo = 0.0;
      std::size_t missing = 0;
      for (const auto& id : r.at("runs")) {
        const std::string s = id.get<std::string>();
        if (fs::exists(run_dir(s) + "/run.h5")) continue;
        ++missing;
        if (counted.insert(s).second) row_todo += estimate_cost(graph.at(s).run.config).driven_particle_steps;
      }
      todo += row_todo;
      fmt::print("  {:<14} {:<26} {:>3} runs, {:>3} to make{}\n", k.at("name").get<std::string>(), r.at("label").get<std::string>(),
                 r.at("runs").size(), missing,
                 row_todo > 0 && speed ? fmt::format(", ~{:.0f} core-min", row_todo / speed->particle_steps_per_s / 60.0) : "");
    }
  if (speed)
    fmt::print("plan: {:.3g} driven particle-steps to go: about {:.0f} core-minutes at {:.3g} particle-steps/s (settling packs adds)\n",
               todo, todo / speed->particle_steps_per_s / 60.0, speed->particle_steps_per_s);
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
