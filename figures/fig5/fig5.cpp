// Fig. 5: (a) the axial width sigma (gaussian fits of Fig. 4) and the radial width of the surface erf fit
// against H (as W/sqrt(2), the gaussian width of the erf's derivative, on the same axis: plot.radial_width),
// with the paper's sigma marked (paper.sigma, plot.sigma_line); (b) (the paper's inset, as its own panel so
// it hides nothing) the offset a against H with the fit a = min(1, exp(-(H - H*)/lambda)), its plateau and
// H* marked, the paper's H* +- error shaded (paper.H_star, paper.H_star_err, plot.H_star_band), and the
// surface omega_0 of Fig. 1 for comparison. Every fill height of the sweep is drawn. Drawn by fig5.gp.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/ensemble.hpp"
#include "pipeline/registry.hpp"
#include "pipeline/json_numbers.hpp"
#include "pipeline/pooled_onset.hpp"
#include "io/text_file.hpp"

namespace dem::app::figures {

namespace {

void build_fig5(const FigureContext& ctx) {
  plot::Table t;
  add_height_columns(t);
  const std::vector<std::string> quantities = {"sigma_over_Rs", "W_over_Rs", "a", "amplitude"};
  for (const auto& q : quantities) add_pooled_columns(t, q);
  for (const auto& run : ctx.runs) {
    std::vector<double> row = height_row(run);
    for (const auto& q : quantities) push_pooled(row, pooled(run, q));
    t.add(row);
  }
  // H* per realisation, from its own offsets a(H) (with its within-run errors), then pooled: the spread
  // of the realisations' H* is its error.
  const std::size_t n = static_cast<std::size_t>(ctx.realisations);
  std::vector<SweepPoint> sweep;
  for (const auto& run : ctx.runs) sweep.push_back({&run.ensemble, run.H_over_Rs});
  const PooledOnset onset = pooled_onset(sweep, n);
  const auto& H_star = onset.h_star;
  const auto& H_star_fixed = onset.h_star_fixed;
  const auto& lambda = onset.lambda;
  const auto& hs = onset.values;
  const auto& hs_err = onset.errors;
  nlohmann::json fit = {{"model", "a = min(1, exp(-(H - H*)/lambda)), fitted per realisation"}, {"realisations", n},
                        {"H_star_n", H_star.n}, {"H_star_sem", finite_or_null(H_star.sem)}, {"H_star_sd", finite_or_null(H_star.sd)},
                        {"H_star_within", finite_or_null(H_star.within)}, {"H_star_within_fixed", finite_or_null(H_star_fixed.within)},
                        {"H_star_values", nlohmann::json::array()}, {"H_star_errors", nlohmann::json::array()}};
  for (std::size_t k = 0; k < n; ++k) fit["H_star_values"].push_back(finite_or_null(hs[k])), fit["H_star_errors"].push_back(finite_or_null(hs_err[k]));
  double h_star_err = NAN;
  if (H_star.n > 0) {
    // The error of H*: the realisations' spread (sem); with one realisation, its own fit error, said so.
    const bool spread = std::isfinite(H_star.sem);
    fit["H_star_over_Rs"] = H_star.mean;
    fit["H_star_err"] = spread ? H_star.sem : H_star.within;
    fit["H_star_err_kind"] = spread ? "standard error over realisations" : "within-run fit error (one realisation)";
    fit["lambda_over_Rs"] = lambda.mean;
    fit["lambda_err"] = finite_or_null(std::isfinite(lambda.sem) ? lambda.sem : lambda.within);
    h_star_err = spread ? H_star.sem : H_star.within;
  }
  io::write_text_atomically(ctx.results / (ctx.name + "_fit.json"), fit.dump(2) + "\n");
  t.header.push_back("sigma: axial gaussian width; W: radial width of the surface erf fit; a: axial offset; amplitude: surface omega_0 "
                     "of the erf fit; each the mean over realisations, _sem its standard error, _n realisations with a value, _within "
                     "the mean within-run error; nan: no decay or every fit flagged");
  t.header.push_back("H* fit: " + fit.dump());
  const auto csv = write_table(ctx, ctx.name, t);
  GnuplotVariables v;
  v.string("caption", caption_line(ctx, "error bars: standard error over realisations (x: one); H*: mean and s.e. of the realisations' fits"));
  v.string("csv", csv.string());
  height_axis_variables(ctx, v);
  const bool sqrt2 = text_setting(ctx, "plot", "radial_width") == "W/sqrt2";
  v.number("W_scale", sqrt2 ? 1.0 / std::sqrt(2.0) : 1.0);
  v.string("W_title", sqrt2 ? "radial W/√2 (surface erf)" : "radial W (surface erf)");
  v.number("sigma_paper", number_setting(ctx, "paper", "sigma"));
  v.number("sigma_line", flag_setting(ctx, "plot", "sigma_line") ? 1 : 0);
  v.number("H_star_paper", number_setting(ctx, "paper", "H_star"));
  v.number("H_star_paper_err", number_setting(ctx, "paper", "H_star_err"));
  v.number("H_star_band", flag_setting(ctx, "plot", "H_star_band") ? 1 : 0);
  v.number("H_star", H_star.n > 0 ? H_star.mean : NAN);
  v.number("H_star_err", h_star_err);
  v.number("lambda", H_star.n > 0 ? lambda.mean : NAN);
  v.number("H_star_n", static_cast<double>(H_star.n));
  render(ctx, v, "Fig. 5: widths and offset versus H");
}

std::vector<std::string> fig5_outputs(const nlohmann::json&) { return {"fig5.png", "fig5.pdf", "fig5.csv", "fig5_fit.json"}; }

}  // namespace

FigureUnit fig5_unit() {
  using spec::SettingKind;
  std::vector<spec::FigureSetting> s;
  s.push_back(setting_of("paper", "H_star", SettingKind::number, "0.6", "0.65", "R_s: the paper's onset of axial shear H* (also the claims report's)"));
  s.back().min = 0.0, s.back().max = 2.0;
  s.push_back(setting_of("paper", "H_star_err", SettingKind::number, "0.02", "0.05", "R_s: its error in the paper"));
  s.back().min = 0.0, s.back().max = 1.0;
  s.push_back(setting_of("paper", "sigma", SettingKind::number, "0.18", "0.25", "R_s: the paper's axial width sigma (also the claims report's)"));
  s.back().min = 0.0, s.back().max = 2.0;
  s.push_back(setting_of("plot", "x", SettingKind::text, "\"H_m/R_s\"", "\"H/R_s\"",
               "the x axis: the measured free surface H_m (with its standard error) or the fill height asked H"));
  s.back().choices = {"H_m/R_s", "H/R_s"};
  s.push_back(setting_of("plot", "radial_width", SettingKind::text, "\"W/sqrt2\"", "\"W\"",
               "the surface erf width as W/sqrt(2) (the gaussian width of its derivative, comparable with sigma) or W"));
  s.back().choices = {"W/sqrt2", "W"};
  s.push_back(setting_of("plot", "sigma_line", SettingKind::flag, "true", "false", "draw the paper's sigma as a dashed line in (a)"));
  s.push_back(setting_of("plot", "H_star_band", SettingKind::flag, "true", "false", "shade the paper's H* +- its error in (b)"));
  return {"fig5", build_fig5, s, fig5_outputs};
}

}  // namespace dem::app::figures
