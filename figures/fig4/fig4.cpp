// Fig. 4: (a) the axial profile omega(h)/Omega on the axis (r < axis_radius) for fill heights above H*,
// each with its fit a + (1 - a) exp(-h^2/(2 sigma^2)) (plot.fits); (b) the collapse ((omega/Omega) - a)/(1 - a)
// against h/sigma onto exp(-x^2/2) (plot.collapse), the error bars scaled by 1/(1 - a). Runs whose fit
// failed in every realisation are in the CSV with nan a and sigma, and not in (b). Drawn by fig4.gp.
#include <cmath>

#include "pipeline/registry.hpp"

namespace dem::app::figures {

namespace {

void build_fig4(const FigureContext& ctx) {
  const double rs = ctx.split_radius;
  plot::Table t;
  t.columns = {"run", "H_over_Rs", "h_over_Rs"};
  add_pooled_columns(t, "ratio");
  for (const char* c : {"a", "a_sem", "sigma_over_Rs", "sigma_sem", "h_over_sigma", "scaled", "scaled_sem"}) t.columns.push_back(c);
  std::vector<double> a_means, sigma_means;
  std::vector<std::string> titles;
  int k = 0;
  for (const auto& run : ctx.runs) {
    // The gaussian of the mean a and sigma over the realisations whose profile decays.
    const Pooled a = pooled(run, "a"), sigma_rs = pooled(run, "sigma_over_Rs");
    const double sigma = sigma_rs.mean * rs;
    const PooledBins p = pooled_bins(run, "axial");
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      if (!(p.n[i] > 0) || p.x[i] > run.H) continue;
      const double y = p.mean[i];
      std::vector<double> row{static_cast<double>(k), run.H_over_Rs, p.x[i] / rs};
      push_pooled(row, {y, p.sem[i], p.within[i], p.n[i]});
      row.insert(row.end(), {a.mean, a.sem, sigma_rs.mean, sigma_rs.sem, p.x[i] / sigma, (y - a.mean) / (1.0 - a.mean),
                             p.sem[i] / (1.0 - a.mean)});
      t.add(row);
    }
    a_means.push_back(a.mean);
    sigma_means.push_back(sigma_rs.mean);
    char title[64];
    std::snprintf(title, sizeof title, "H = %.2f R_s", run.H_over_Rs);
    titles.push_back(title);
    ++k;
  }
  t.header.push_back("axial profile on the axis, omega/Omega: mean over realisations, _sem its standard error, _n realisations, "
                     "_within the mean within-run error; scaled = (ratio - a)/(1 - a), scaled_sem = ratio_sem/(1 - a)");
  t.header.push_back("a, sigma: means (and standard errors) over the realisations of the fit a + (1 - a) exp(-h^2/(2 sigma^2)) "
                     "(nan: no realisation decays or every fit flagged)");
  const auto csv = write_table(ctx, ctx.name, t);
  GnuplotVariables v;
  v.string("caption", caption_line(ctx, "error bars: standard error over realisations; curves: the realisations' mean a and σ"));
  v.string("csv", csv.string());
  v.number("n_runs", k);
  v.number("axis_radius", ctx.runs.front().data.axis_radius);
  v.numbers("a_mean", a_means);
  v.numbers("sigma_mean", sigma_means);
  v.strings("titles", titles);
  v.number("fits", flag_setting(ctx, "plot", "fits") ? 1 : 0);
  v.number("collapse", flag_setting(ctx, "plot", "collapse") ? 1 : 0);
  v.number("collapse_x_max", number_setting(ctx, "plot", "collapse_x_max"));
  render(ctx, v, "Fig. 4: axial profiles and their gaussian collapse");
}

std::vector<std::string> fig4_outputs(const nlohmann::json&) { return {"fig4.png", "fig4.pdf", "fig4.csv"}; }

}  // namespace

FigureUnit fig4_unit() {
  using spec::SettingKind;
  std::vector<spec::FigureSetting> s;
  s.push_back(setting_of("plot", "fits", SettingKind::flag, "true", "false", "draw each height's gaussian fit in (a)"));
  s.push_back(setting_of("plot", "collapse", SettingKind::flag, "true", "false", "draw the collapse onto exp(-x^2/2) as panel (b)"));
  s.push_back(setting_of("plot", "collapse_x_max", SettingKind::number, "4", "2.5", "the h/sigma range of the collapse panel"));
  s.back().min = 0.5, s.back().max = 20.0;
  return {"fig4", build_fig4, s, fig4_outputs};
}

}  // namespace dem::app::figures
