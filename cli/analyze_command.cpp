// `shear3d analyze DIR/run.h5 [--out FILE]`: the numbers a run contributes to the figures, as JSON
// (analysis.json). Ratios are omega/Omega; errors are standard errors from the blocking analysis.
//   file, run_id, split_radius, H (fill height, d), H_over_Rs, H_s (from the packing fraction, d)
//   H_measured, H_measured_over_Rs   the free surface H_m averaged over the run: where phi(h) falls to half
//                                    its bulk value (bulk_fraction); H and H_m both count from the tops of
//                                    the bottom grains (h = 0)
//   bottom                           geometry.bottom
//   layering {h_edges, density}      grain centres per d^3 in 0.1 d slices (r < R_out - 1 d), n(h)
//   omega0_over_Omega, omega0_err    mean of the surface bins with r < axis_radius (the axis)
//   surface_fit {amplitude, amplitude_err, R_c, R_c_err, R_c_over_Rs, W, W_err, chi2_per_dof, converged, ok}
//                                    or {ok: false, error} when there is nothing to fit
//   R_c_max_shear, R_c_max_shear_over_Rs   where the smoothed shear rate peaks (d, R_s)
//   axial_decay                      whether omega(h) on the axis falls below 0.9 Omega (>= 4 bins)
//   axial_fit {a, a_err, sigma, sigma_err, sigma_over_Rs, chi2_per_dof, converged, ok} or null
//   fixed_block_errors {omega0_err, amplitude_err, R_c_err, W_err, a_err, sigma_err}: the same fits with the
//                                    fixed-block errors (protocol.blocks blocks, the estimate before the
//                                    blocking analysis) as input, for comparison; a key is absent where
//                                    its fit is (a_err, sigma_err only with an axial fit)
//   correlation {surface_tau_int_median, surface_tau_int_max, axis_tau_int (mean over the omega_0 bins),
//                axial_tau_int_median, bins_without_plateau (surface + axial bins with grains where the
//                blocking found no plateau), sample_interval}: integrated autocorrelation times in tau,
//                var(mean) = 2 tau_int var / T (white noise: sample_interval / 2)
//   target {observable, target, reached, met, averaged_time}   runs averaged to a target error only
//   steady_state {verdict ("steady", "not steady", "untested"), steady, test, line, series {omega_0, drive_torque:
//                {tested, samples, window (tau), mean, slope (per tau), slope_err, t, drift (slope x window),
//                flagged} or {tested: false, reason}}}: the trend test of analysis/steady_state.hpp on run.h5's
//                /observables over the averaging window
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "analysis/ensemble.hpp"
#include "analysis/profile_fits.hpp"
#include "analysis/steady_state.hpp"
#include "steady/steady_check.hpp"
#include "steady/steady_plot.hpp"
#include "cli/commands.hpp"
#include "pipeline/figure_numbers.hpp"
#include "pipeline/json_numbers.hpp"
#include "core/error.hpp"
#include "io/run_file_data.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace {

struct Ratio {
  std::vector<double> x, value, err;
};

// The bins with grains of a profile, as omega/Omega with the given errors.
Ratio ratio_of(const io::RunProfile& p, const std::vector<double>& err, double omega) {
  Ratio r;
  for (std::size_t i = 0; i < p.centers.size(); ++i) {
    if (!(p.count[i] > 0.0)) continue;  // an empty bin has no estimate
    r.x.push_back(p.centers[i]);
    r.value.push_back(p.omega[i] / omega);
    r.err.push_back(err[i] / std::fabs(omega));
  }
  return r;
}

struct RunScales {
  double omega, rs, H, r_out, axis_radius;
};

// omega_0 and the profile fits of a run, with the given standard errors of the surface and axial profiles.
nlohmann::json fit_profiles(const io::RunFileData& d, const RunScales& c, const std::vector<double>& surface_err,
                            const std::vector<double>& axial_err) {
  nlohmann::json out;
  const Ratio surface = ratio_of(d.surface, surface_err, c.omega);
  double w0 = 0.0, w0_var = 0.0;
  int n0 = 0;
  for (std::size_t i = 0; i < surface.x.size(); ++i)
    if (surface.x[i] < c.axis_radius) w0 += surface.value[i], w0_var += surface.err[i] * surface.err[i], ++n0;
  if (n0 > 0) {
    out["omega0_over_Omega"] = w0 / n0;
    out["omega0_err"] = std::sqrt(w0_var) / n0;
  }
  if (c.omega == 0.0 || surface.x.size() < 5) {  // nothing to fit: no drive, or too few bins with grains
    out["surface_fit"] = {{"ok", false}, {"error", c.omega == 0.0 ? "drive.omega = 0" : "fewer than 5 surface bins with grains"}};
    out["axial_fit"] = nullptr;
    return out;
  }
  const auto s = analysis::fit_surface_profile(surface.x, surface.value, surface.err, c.rs);
  // A fit that fails says so: not converged, or parameters outside what a profile in this cell can mean.
  const bool surface_ok = s.converged && s.amplitude > 0.0 && s.amplitude < 1.5 && s.R_c > 0.0 && s.R_c < c.r_out &&
                          s.width < c.r_out && s.R_c_err < 0.5 * c.rs;
  out["surface_fit"] = {{"amplitude", s.amplitude}, {"amplitude_err", s.amplitude_err}, {"R_c", s.R_c},
                        {"R_c_err", s.R_c_err}, {"R_c_over_Rs", s.R_c / c.rs}, {"W", s.width}, {"W_err", s.width_err},
                        {"chi2_per_dof", s.chi2_per_dof}, {"converged", s.converged}, {"ok", surface_ok}};
  const double rc_shear = analysis::max_shear_radius(surface.x, surface.value);
  out["R_c_max_shear"] = rc_shear;
  out["R_c_max_shear_over_Rs"] = rc_shear / c.rs;
  const Ratio axial = ratio_of(d.axial, axial_err, c.omega);
  // The gaussian needs a decay to fit: below H* the axis turns with the disk at every height and the
  // model degenerates (sigma -> infinity), so the fit is reported only where omega(h) falls below 0.9 Omega.
  double lowest = 1.0;
  for (const double v : axial.value) lowest = std::min(lowest, v);
  if (axial.x.size() >= 4) out["axial_decay"] = lowest < 0.9;
  if (axial.x.size() >= 4 && lowest < 0.9) {
    const auto a = analysis::fit_axial_profile(axial.x, axial.value, axial.err, c.H);
    const bool axial_ok = a.converged && a.offset > -0.2 && a.offset < 1.0 && a.sigma > 0.0 && a.sigma < 2.0 * c.H &&
                          a.sigma_err < a.sigma;
    out["axial_fit"] = {{"a", a.offset}, {"a_err", a.offset_err}, {"sigma", a.sigma}, {"sigma_err", a.sigma_err},
                        {"sigma_over_Rs", a.sigma / c.rs}, {"chi2_per_dof", a.chi2_per_dof}, {"converged", a.converged},
                        {"ok", axial_ok}};
  }
  return out;
}

// The errors of the fits as `fit_profiles` gives them, by their analysis.json names.
nlohmann::json fit_errors(const nlohmann::json& fits) {
  nlohmann::json e = nlohmann::json::object();
  if (fits.contains("omega0_err")) e["omega0_err"] = fits["omega0_err"];
  const auto& s = fits["surface_fit"];
  for (const char* k : {"amplitude_err", "R_c_err", "W_err"})
    if (s.contains(k)) e[k] = s[k];
  if (fits.contains("axial_fit") && fits["axial_fit"].is_object())
    for (const char* k : {"a_err", "sigma_err"}) e[k] = fits["axial_fit"][k];
  return e;
}

// Correlation times of the profiles' bins with grains.
nlohmann::json correlation(const io::RunFileData& d) {
  std::vector<double> surface, axis, axial;
  long no_plateau = 0;
  for (std::size_t i = 0; i < d.surface.centers.size(); ++i) {
    if (!(d.surface.count[i] > 0.0)) continue;
    no_plateau += d.surface.plateau[i] == 0.0;
    if (std::isnan(d.surface.tau_int[i])) continue;
    surface.push_back(d.surface.tau_int[i]);
    if (d.surface.centers[i] < d.axis_radius) axis.push_back(d.surface.tau_int[i]);
  }
  for (std::size_t i = 0; i < d.axial.centers.size(); ++i) {
    if (!(d.axial.count[i] > 0.0)) continue;
    no_plateau += d.axial.plateau[i] == 0.0;
    if (!std::isnan(d.axial.tau_int[i])) axial.push_back(d.axial.tau_int[i]);
  }
  double axis_mean = NAN;
  if (!axis.empty()) {
    axis_mean = 0.0;
    for (const double t : axis) axis_mean += t;
    axis_mean /= static_cast<double>(axis.size());
  }
  return {{"surface_tau_int_median", analysis::median(surface)},
          {"surface_tau_int_max", surface.empty() ? NAN : *std::max_element(surface.begin(), surface.end())},
          {"axis_tau_int", axis_mean},
          {"axial_tau_int_median", analysis::median(axial)},
          {"bins_without_plateau", no_plateau},
          {"sample_interval", d.sample_interval}};
}

nlohmann::json steady_json(const analysis::SteadyVerdict& v) {
  nlohmann::json j;
  j["verdict"] = v.verdict;
  j["steady"] = v.verdict == "steady";
  j["test"] = analysis::steady_test_text();
  for (const auto& t : v.tests) {
    nlohmann::json s = {{"tested", t.tested}, {"samples", t.samples}, {"window", t.window}};
    if (t.tested)
      s.update({{"mean", t.mean}, {"slope", t.slope}, {"slope_err", t.slope_err}, {"t", t.t}, {"drift", t.drift}, {"flagged", t.flagged}});
    else
      s["reason"] = t.reason;
    j["series"][t.name] = s;
  }
  j["line"] = v.line();
  return j;
}

}  // namespace

const std::vector<FigureNumber>& figure_numbers() {
  static const std::vector<FigureNumber> table = {
      {"H_measured_over_Rs", "", "H_measured_over_Rs", "", "", false},
      {"omega0_over_Omega", "", "omega0_over_Omega", "omega0_err", "omega0_err", false},
      {"amplitude", "surface_fit", "amplitude", "amplitude_err", "amplitude_err", false},
      {"R_c_over_Rs", "surface_fit", "R_c", "R_c_err", "R_c_err", true},
      {"R_c_max_shear_over_Rs", "", "R_c_max_shear", "", "", true},
      {"W_over_Rs", "surface_fit", "W", "W_err", "W_err", true},
      {"a", "axial_fit", "a", "a_err", "a_err", false},
      {"sigma_over_Rs", "axial_fit", "sigma", "sigma_err", "sigma_err", true},
  };
  return table;
}

const FigureNumber* figure_number(const std::string& name) {
  for (const auto& q : figure_numbers())
    if (name == q.name) return &q;
  return nullptr;
}

double analysed(const nlohmann::json& j, const std::string& fit, const std::string& key) {
  const nlohmann::json* o = &j;
  if (!fit.empty()) {
    if (!j.contains(fit) || j.at(fit).is_null() || !j.at(fit).value("ok", true)) return NAN;
    o = &j.at(fit);
  }
  return o->contains(key) && o->at(key).is_number() ? o->at(key).get<double>() : NAN;
}

nlohmann::json analyse_run_file(const std::string& run_file) { return analyse_run_data(io::read_run_file(run_file), run_file); }

nlohmann::json analyse_run_data(const io::RunFileData& d, const std::string& run_file) {
  const auto cfg = nlohmann::json::parse(d.config_json);
  // H is the fill height the pack was cut at (grain centres <= H), as in the spec; H_s (from the grain
  // volume and the bulk packing fraction) is reported beside it.
  const RunScales c{cfg.at("omega").get<double>(), cfg.at("split_radius").get<double>(), cfg.at("fill_height").get<double>(),
                    cfg.at("outer_radius").get<double>(), d.axis_radius};
  nlohmann::json out;
  out["file"] = run_file;
  out["run_id"] = d.run_id;
  out["split_radius"] = c.rs;
  out["H"] = c.H;
  out["H_over_Rs"] = c.H / c.rs;
  out["H_s"] = d.packing.surface_height;
  out["H_measured"] = finite_or_null(d.heights.free_surface_height);
  out["H_measured_over_Rs"] = finite_or_null(d.heights.free_surface_height / c.rs);
  out["bulk_fraction"] = finite_or_null(d.heights.bulk_fraction);
  out["bottom"] = cfg.contains("bottom") ? cfg.at("bottom").get<std::string>() : std::string("rings");
  out["layering"] = {{"h_edges", d.heights.density_edges}, {"density", d.heights.density}};
  out.update(fit_profiles(d, c, d.surface.omega_err, d.axial.omega_err));
  out["fixed_block_errors"] = fit_errors(fit_profiles(d, c, d.surface.omega_err_fixed, d.axial.omega_err_fixed));
  out["correlation"] = correlation(d);
  out["steady_state"] = steady_json(steady::check_steady_state(d.observables));
  if (!d.target.observable.empty())
    out["target"] = {{"observable", d.target.observable}, {"target", d.target.target}, {"reached", finite_or_null(d.target.reached)},
                     {"met", d.target.met}, {"averaged_time", d.target.averaged_time}};
  return out;
}

int analyze_command(const std::string& run_file, const std::string& out_file, const std::string& steady_plot) {
  const io::RunFileData d = io::read_run_file(run_file);
  const nlohmann::json out = analyse_run_data(d, run_file);
  // The one-line verdict on stderr: stdout may be the JSON itself.
  fmt::print(stderr, "{}: steady state: {}\n", run_file, out["steady_state"]["line"].get<std::string>());
  if (!steady_plot.empty()) {
    const auto cfg = nlohmann::json::parse(d.config_json);
    steady::SteadyPlotInput in{&d, cfg.at("omega").get<double>(), cfg.at("split_radius").get<double>(),
                               cfg.at("fill_height").get<double>(), steady::check_steady_state(d.observables), run_file};
    steady::draw_steady_plot(in, steady_plot);
  }
  if (out_file.empty()) fmt::print("{}\n", out.dump(2));
  else io::write_text_atomically(out_file, out.dump(2) + "\n");
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
