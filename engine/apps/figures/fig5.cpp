// Fig. 5: (a) the axial width sigma (gaussian fits of Fig. 4) and the radial width W of the surface erf
// fit against H, with sigma = 0.18 R_s marked; (b) (the paper's inset) the offset a against H, fitted by a = exp(-(H - H*)/lambda)
// (the paper: a approaches 1 exponentially; extrapolating to a = 1 gives H* = 0.60 +- 0.02 R_s), and the
// surface omega_0 of Fig. 1 for comparison.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/ensemble.hpp"
#include "apps/figures/builders.hpp"
#include "apps/json_numbers.hpp"
#include "apps/pooled_onset.hpp"
#include "io/text_file.hpp"

namespace dem::app::figures {


void build_fig5(const FigureContext& ctx) {
  plot::Table t;
  add_height_columns(t);
  const std::vector<std::string> quantities = {"sigma_over_Rs", "W_over_Rs", "a", "amplitude"};
  for (const auto& q : quantities) add_pooled_columns(t, q);
  double y_top = 0.6;  // R_s: sigma ~ 0.18 and W up to ~0.5 at the paper's size; taller when ours are
  for (const auto& run : ctx.runs) {
    std::vector<double> row = height_row(run);
    for (const auto& q : quantities) push_pooled(row, pooled(run, q));
    for (const char* q : {"sigma_over_Rs", "W_over_Rs"}) {
      const Pooled p = pooled(run, q);
      if (std::isfinite(p.mean)) y_top = std::max(y_top, 1.1 * (p.mean + (std::isfinite(p.sem) ? p.sem : 0.0)));
    }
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
  std::string curve;
  if (H_star.n > 0) {
    // The error of H*: the realisations' spread (sem); with one realisation, its own fit error, said so.
    const bool spread = std::isfinite(H_star.sem);
    fit["H_star_over_Rs"] = H_star.mean;
    fit["H_star_err"] = spread ? H_star.sem : H_star.within;
    fit["H_star_err_kind"] = spread ? "standard error over realisations" : "within-run fit error (one realisation)";
    fit["lambda_over_Rs"] = lambda.mean;
    fit["lambda_err"] = finite_or_null(std::isfinite(lambda.sem) ? lambda.sem : lambda.within);
    char buf[200];
    std::snprintf(buf, sizeof buf, "(x > %g ? exp(-(x - %g)/%g) : 1/0) with lines lc rgb 'black' title 'fit: H* = %.3f +- %.3f R_s, n = %zu'",
                  H_star.mean, H_star.mean, lambda.mean, H_star.mean, spread ? H_star.sem : H_star.within, H_star.n);
    curve = buf;
  }
  io::write_text_atomically(ctx.results / (ctx.name + "_fit.json"), fit.dump(2) + "\n");
  t.header.push_back("sigma: axial gaussian width; W: radial width of the surface erf fit; a: axial offset; amplitude: surface omega_0 "
                     "of the erf fit; each the mean over realisations, _sem its standard error, _n realisations with a value, _within "
                     "the mean within-run error; nan: no decay or every fit flagged");
  t.header.push_back("H* fit: " + fit.dump());
  const auto csv = write_table(ctx, ctx.name, t);
  // Two panels side by side (the paper's inset as its own panel: nothing of the widths hides under it).
  std::string s = "set multiplot\nset origin 0, 0.03\nset size 0.6, 0.97\nset grid lc rgb '#dddddd'\nset xrange [0:1.2]\n"
                  "set yrange [0:" + std::to_string(y_top) + "]\nset xlabel 'H_m / R_s (measured free surface)'\nset ylabel '{/Symbol s} / R_s'\nset key top left\n"
                  "set label 1 '(a)' at graph 0.92, graph 0.95\n"
                  "plot " + pooled_plot(csv.string(), 6, "pt 7 ps 1.2", "lc rgb '#b2182b'", "axial {/Symbol s} (bulk)") + ", \\\n     " +
                  pooled_plot(csv.string(), 10, "pt 1 ps 1.2", "lc rgb '#2166ac'", "radial W (surface)") + ", \\\n"
                  "     0.18 with lines dt 2 lc rgb 'black' title '{/Symbol s} = 0.18 R_s'\n"
                  "set origin 0.6, 0.03\nset size 0.4, 0.97\nset xrange [0.3:1.2]\nset xtics 0.2\nset yrange [0:1.1]\n"
                  "set ylabel 'a, {/Symbol w}_0 / {/Symbol W}'\nset key at graph 0.03, graph 0.03 left bottom Left reverse font ',13' samplen 1.5\nset label 1 '(b)' at graph 0.9, graph 0.95\n"
                  "plot " + pooled_plot(csv.string(), 14, "pt 7 ps 0.8", "lc rgb '#b2182b'", "a (axial)") + ", \\\n     " +
                  pooled_plot(csv.string(), 18, "pt 8 ps 0.8", "lc rgb '#1b7837'", "{/Symbol w}_0 (surface)") +
                  (curve.empty() ? "" : ", \\\n     " + curve) + "\nunset multiplot\n";
  const std::string note = "set label 9 '" + error_bar_note(ctx, true) + "; H*: mean and standard error of the fits of the realisations' "
                           "at screen 0.99, screen 0.982 right font ',12'\n";
  render(ctx, note + s, "Fig. 5: widths and offset versus H");
}

}  // namespace dem::app::figures
