// Fig. 4: the axial profile omega(h)/Omega on the axis (r < axis_radius) for fill heights above H*,
// each with its fit a + (1 - a) exp(-h^2/(2 sigma^2)) (left), and the collapse ((omega/Omega) - a)/(1 - a)
// against h/sigma onto exp(-x^2/2) (right). Runs whose fit failed are listed in the CSV, not plotted.
#include <cmath>

#include "apps/figures/builders.hpp"

namespace dem::app::figures {

void build_fig4(const FigureContext& ctx) {
  const double rs = ctx.split_radius;
  plot::Table t;
  t.columns = {"run", "H_over_Rs", "h_over_Rs"};
  add_pooled_columns(t, "ratio");
  for (const char* c : {"a", "a_sem", "sigma_over_Rs", "sigma_sem", "h_over_sigma", "scaled"}) t.columns.push_back(c);
  int k = 0;
  std::string fits;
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
      row.insert(row.end(), {a.mean, a.sem, sigma_rs.mean, sigma_rs.sem, p.x[i] / sigma, (y - a.mean) / (1.0 - a.mean)});
      t.add(row);
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%g + (1 - %g) * exp(-x**2 / (2 * %g**2)) lc %d dt 2 notitle", fits.empty() ? "" : ", ",
                  a.mean, a.mean, sigma_rs.mean, k + 1);
    if (std::isfinite(a.mean) && std::isfinite(sigma_rs.mean)) fits += buf;
    ++k;
  }
  t.header.push_back("axial profile on the axis, omega/Omega: mean over realisations, _sem its standard error, _n realisations, "
                     "_within the mean within-run error");
  t.header.push_back("a, sigma: means (and standard errors) over the realisations of the fit a + (1 - a) exp(-h^2/(2 sigma^2)) "
                     "(nan: no realisation decays or every fit flagged)");
  const auto csv = write_table(ctx, ctx.name, t);
  const std::string f = "'" + csv.string() + "'";
  std::string s = "set multiplot layout 1,2\nset grid lc rgb '#dddddd'\n"
                  "set xlabel 'h / R_s'\nset ylabel '{/Symbol w} / {/Symbol W}'\nset yrange [0:1.15]\nset key top right\n"
                  "set title '(b) simulation: {/Symbol w}(h) on the axis'\n"
                  "plot for [k=0:" + std::to_string(k - 1) + "] " + f +
                  " using ($1==k ? $3 : NaN):4:5 with yerrorbars pt 7 ps 0.8 lc k+1 title sprintf('H = %.2f R_s', "
                  "word('" ;
  for (const auto& run : ctx.runs) s += std::to_string(run.H_over_Rs) + " ";
  s += "', k+1)+0)";
  s += fits.empty() ? "\n" : ", " + fits + "\n";
  s += "set title 'collapse'\nset xlabel 'h / {/Symbol s}'\nset ylabel '({/Symbol w}/{/Symbol W} - a) / (1 - a)'\n"
       "set xrange [0:4]\nset yrange [-0.3:1.2]\n"
       "plot for [k=0:" + std::to_string(k - 1) + "] " + f + " using ($1==k ? $12 : NaN):13 with points pt 7 ps 0.8 lc k+1 notitle, \\\n"
       "     exp(-x**2/2) with lines lw 2 lc rgb 'black' title 'exp(-x^2/2)'\nunset multiplot\n";
  const std::string note = "set label 9 '" + error_bar_note(ctx, false) + "; fits: mean a and {/Symbol s} of the realisations' "
                           "at screen 0.99, screen 0.982 right font ',12'\n";
  render(ctx, note + s, "Fig. 4: axial profiles and their gaussian collapse");
}

}  // namespace dem::app::figures
