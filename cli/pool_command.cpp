// The pooling step: the realisations of one fill height (their analysis.json and run.h5) into
// RESULTS/ensemble/<label>.json. Every figure, the claims report and the regression read these files,
// never the runs a second time. Layout (documented for users in figures/README.md):
//   H, H_over_Rs, label, realisations (planned), runs [{id, realisation, seed}]
//   numbers.<quantity> (H_measured_over_Rs: the free surface H_m of each run; omega0_over_Omega, amplitude,
//     R_c_over_Rs, R_c_max_shear_over_Rs, W_over_Rs, a, sigma_over_Rs) = {mean, sem, sd, n, within, within_fixed, values[k], errors[k], errors_fixed[k]}
//     mean, sem, sd, n: over the realisations with a value (sem = sd/sqrt(n): the error bars);
//     within: mean of the realisations' within-run (blocking) errors; within_fixed: the same from
//     fixed blocks (the estimate before blocking analysis, for comparison); values/errors: per
//     realisation (null: missing, e.g. a fit flagged not ok)
//   axial_decay = {decaying, known, pooled, pooled_lowest, values[k]}: realisations whose axial profile
//     falls below 0.9 Omega, of those with a profile, whether the pooled profile does (and its lowest
//     omega/Omega), and per realisation (null: no profile)
//   profiles.surface / profiles.axial = {x (bin centres, d), mean, sem, n, within} of omega/Omega;
//   profiles.layering = the same of n(h), grain centres per d^3 (x: h, d; within 0)
//   field = {r_edges, h_edges (d), n_r, n_h, mean, sem, n, within} of omega/Omega, [h][r] row-major
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "analysis/ensemble.hpp"
#include "cli/batch.hpp"
#include "pipeline/figure_numbers.hpp"
#include "pipeline/json_numbers.hpp"
#include "core/error.hpp"
#include "io/run_file_data.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace fs = std::filesystem;

namespace {

nlohmann::json pooled_json(const std::vector<double>& values, const std::vector<double>& errors,
                           const std::vector<double>& errors_fixed) {
  const auto p = analysis::pool(values, errors);
  const auto f = analysis::pool(values, errors_fixed);
  return {{"mean", finite_or_null(p.mean)}, {"sem", finite_or_null(p.sem)}, {"sd", finite_or_null(p.sd)}, {"n", p.n},
          {"within", finite_or_null(p.within)}, {"within_fixed", finite_or_null(f.within)}, {"values", list_of(values)},
          {"errors", list_of(errors)}, {"errors_fixed", list_of(errors_fixed)}};
}

// Bin by bin over the realisations: omega/Omega where a realisation has grains in the bin.
struct BinPool {
  std::vector<std::vector<double>> values, within;  // [bin][realisation]
  void resize(std::size_t bins) {
    if (values.size() < bins) values.resize(bins), within.resize(bins);
  }
  void add(std::size_t bin, double v, double e) { values[bin].push_back(v), within[bin].push_back(e); }
  nlohmann::json json() const {
    std::vector<double> mean, sem, within_mean;
    std::vector<std::size_t> n;
    for (std::size_t b = 0; b < values.size(); ++b) {
      const auto p = analysis::pool(values[b], within[b]);
      mean.push_back(p.mean), sem.push_back(p.sem), n.push_back(p.n), within_mean.push_back(p.within);
    }
    return {{"mean", list_of(mean)}, {"sem", list_of(sem)}, {"n", n}, {"within", list_of(within_mean)}};
  }
};

void add_profile(BinPool& pool, std::vector<double>& x, const io::RunProfile& p, double omega) {
  pool.resize(p.centers.size());
  if (x.size() < p.centers.size()) x = p.centers;
  for (std::size_t i = 0; i < p.centers.size(); ++i)
    if (p.count[i] > 0.0) pool.add(i, p.omega[i] / omega, p.omega_err[i] / std::fabs(omega));
}

}  // namespace

int pool_command(const std::string& plan_path, const std::string& label) {
  const auto plan = nlohmann::json::parse(io::read_text(plan_path));
  const fs::path R = fs::path(plan_path).parent_path();  // this tree's runs, wherever the plan was made
  const nlohmann::json* height = nullptr;
  for (const auto& h : plan.at("heights"))
    if (h.at("label") == label) height = &h;
  if (!height) throw InputError(plan_path + ": no fill height labelled '" + label + "' (see its \"heights\")");
  // The study's R_s, or the ensemble's own where the rows of a study differ in size (the accuracy study).
  const double rs = height->contains("split_radius") ? height->at("split_radius").get<double>() : plan.at("split_radius").get<double>();

  nlohmann::json out = {{"H", height->at("H")}, {"H_over_Rs", height->at("H_over_Rs")}, {"label", label},
                        {"realisations", height->at("runs").size()}, {"runs", nlohmann::json::array()}};
  const auto& kQuantities = figure_numbers();
  const std::size_t nq = kQuantities.size();
  std::vector<std::vector<double>> values(nq), errors(nq), fixed(nq);
  int decaying = 0, known = 0;
  nlohmann::json decay_values = nlohmann::json::array();
  BinPool surface, axial, field, layering;
  std::vector<double> layering_x;
  std::vector<double> surface_x, axial_x, r_edges, h_edges;
  std::size_t n_r = 0, n_h = 0;
  for (const auto& id_json : height->at("runs")) {
    const std::string id = id_json.get<std::string>();
    const fs::path dir = R / "runs" / id;
    const auto j = nlohmann::json::parse(io::read_text(dir / "analysis.json"));
    const io::RunFileData d = io::read_run_file(dir / "run.h5");
    if (d.run_id != id) throw std::runtime_error((dir / "run.h5").string() + " holds run " + d.run_id + ", the plan expects " + id);
    int realisation = 0;
    for (const auto& r : plan.at("runs"))
      if (r.at("id") == id) realisation = r.value("realisation", 0);
    out["runs"].push_back({{"id", id}, {"realisation", realisation}, {"seed", d.seed}});
    const auto fixed_errors = j.contains("fixed_block_errors") ? j.at("fixed_block_errors") : nlohmann::json::object();
    for (std::size_t q = 0; q < nq; ++q) {
      const FigureNumber& Q = kQuantities[q];
      const double scale = Q.per_rs ? 1.0 / rs : 1.0;
      const double v = analysed(j, Q.fit, Q.key) * scale;
      values[q].push_back(v);
      errors[q].push_back(*Q.error ? analysed(j, Q.fit, Q.error) * scale : NAN);
      fixed[q].push_back(*Q.fixed && std::isfinite(v) ? analysed(fixed_errors, "", Q.fixed) * scale : NAN);
    }
    if (j.contains("axial_decay")) ++known, decaying += j.at("axial_decay").get<bool>();
    decay_values.push_back(j.contains("axial_decay") ? j.at("axial_decay") : nlohmann::json());
    const double omega = nlohmann::json::parse(d.config_json).at("omega").get<double>();
    add_profile(surface, surface_x, d.surface, omega);
    add_profile(axial, axial_x, d.axial, omega);
    // n(h): the grain-centre density of every realisation (no within-run error: 0).
    layering.resize(d.heights.density.size());
    if (layering_x.empty())
      for (std::size_t i = 0; i + 1 < d.heights.density_edges.size(); ++i)
        layering_x.push_back(0.5 * (d.heights.density_edges[i] + d.heights.density_edges[i + 1]));
    for (std::size_t i = 0; i < d.heights.density.size(); ++i) layering.add(i, d.heights.density[i], 0.0);
    // Bins are fixed by dr, dh and the cell, from h = 0 up: realisations share every bin they both have.
    if (d.n_h > n_h) n_h = d.n_h, h_edges = d.h_edges;
    n_r = d.n_r, r_edges = d.r_edges;
    field.resize(d.n_h * d.n_r);
    for (std::size_t b = 0; b < d.omega.size(); ++b)
      if (d.count[b] > 0.0) field.add(b, d.omega[b] / omega, d.omega_err[b] / std::fabs(omega));
  }
  nlohmann::json numbers;
  for (std::size_t q = 0; q < nq; ++q) numbers[kQuantities[q].name] = pooled_json(values[q], errors[q], fixed[q]);
  out["numbers"] = numbers;
  const auto surface_json = surface.json(), axial_json = axial.json();
  // The pooled axial profile decays where its lowest mean falls below 0.9 Omega (as analyze judges a run).
  double lowest = 1.0;
  for (const auto& v : axial_json.at("mean"))
    if (v.is_number()) lowest = std::min(lowest, v.get<double>());
  out["axial_decay"] = {{"decaying", decaying}, {"known", known}, {"pooled", known > 0 && lowest < 0.9},
                        {"pooled_lowest", lowest}, {"values", decay_values}};
  out["profiles"] = {{"surface", surface_json}, {"axial", axial_json}};
  out["profiles"]["surface"]["x"] = surface_x;
  out["profiles"]["axial"]["x"] = axial_x;
  out["profiles"]["layering"] = layering.json();
  out["profiles"]["layering"]["x"] = layering_x;
  out["field"] = field.json();
  out["field"]["r_edges"] = r_edges;
  out["field"]["h_edges"] = h_edges;
  out["field"]["n_r"] = n_r;
  out["field"]["n_h"] = n_h;
  const fs::path file = R / "ensemble" / (label + ".json");
  fs::create_directories(file.parent_path());
  io::write_text_atomically(file, out.dump(1) + "\n");
  const auto& rc = numbers.at("R_c_over_Rs");
  fmt::print("pool {}: {} realisations; R_c/R_s = {} +- {} (n = {}) -> {}\n", label, out["runs"].size(), rc.at("mean").dump(),
             rc.at("sem").dump(), rc.at("n").get<std::size_t>(), file.string());
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
