// Fig. 2: omega(r)/Omega at several heights h for two fill heights (the paper: H = 0.4 R_s with
// h = 0.19, 0.50, 0.85 H; H = 0.88 R_s with h = 0.11, 0.23, 0.30, 0.43, 0.70 H), on a log scale.
// Each curve is the height bin of the averaged field that contains h: the mean over realisations, with
// their standard error as error bars.
#include <cmath>

#include "apps/figures/builders.hpp"
#include "io/checkpoint.hpp"
#include "io/png_text.hpp"
#include "render/slice_view.hpp"

namespace dem::app::figures {

void build_fig2(const FigureContext& ctx) {
  const auto& fractions = ctx.plan.at("analysis").at("h_over_H");
  const auto& requested = ctx.plan.at("requested");
  std::string s = "set multiplot layout 1," + std::to_string(requested.size()) + "\nset logscale y\nset yrange [1e-4:2]\n"
                  "set format y '10^{%T}'\nset xlabel 'r / R_s'\nset ylabel '{/Symbol w} / {/Symbol W}'\n"
                  "set xrange [0:1.35]\nset grid lc rgb '#dddddd'\nset key bottom left\n";
  for (std::size_t panel = 0; panel < requested.size(); ++panel) {
    const std::string id = requested[panel].at("id").get<std::string>();
    const FigureRun* run = nullptr;
    for (const auto& r : ctx.runs)
      if (r.id == id) run = &r;
    if (!run) throw std::runtime_error(ctx.name + ": run " + id + " missing");
    const auto& d = run->data;
    const PooledBins field = pooled_bins(*run, "field");
    const auto& edges = run->ensemble.at("field");
    const std::size_t n_r = edges.at("n_r").get<std::size_t>(), n_h = edges.at("n_h").get<std::size_t>();
    std::vector<double> h_edges;
    for (const auto& e : edges.at("h_edges")) h_edges.push_back(e.get<double>());
    plot::Table t;
    t.columns = {"r_over_Rs"};
    std::vector<std::size_t> bins;
    std::vector<std::string> names;
    for (const auto& f : fractions.at(panel)) {
      const double h = f.get<double>() * run->H;
      std::size_t k = 0;
      while (k + 1 < n_h && h_edges[k + 1] <= h) ++k;
      bins.push_back(k);
      char name[32];
      std::snprintf(name, sizeof name, "h = %.2f H", f.get<double>());
      names.push_back(name);
      add_pooled_columns(t, name);
    }
    for (std::size_t i = 0; i < n_r; ++i) {
      std::vector<double> row{0.5 * (d.r_edges[i] + d.r_edges[i + 1]) / ctx.split_radius};
      for (const std::size_t k : bins) {
        const std::size_t at = k * n_r + i;
        push_pooled(row, at < field.mean.size() ? Pooled{field.mean[at], field.sem[at], field.within[at], field.n[at]}
                                                : Pooled{NAN, NAN, NAN, 0.0});
      }
      t.add(row);
    }
    t.header.push_back("H = " + std::to_string(run->H_over_Rs) + " R_s (asked " +
                       std::to_string(requested[panel].at("H_over_Rs").get<double>()) + " R_s); omega/Omega per height bin: "
                       "mean over realisations, _sem its standard error, _n realisations, _within the mean within-run error");
    const auto csv = write_table(ctx, ctx.name + (panel == 0 ? "a" : "b"), t);
    char label[96];
    std::snprintf(label, sizeof label, "(%c) H = %.2f R_s", static_cast<char>('a' + panel), run->H_over_Rs);
    // column 2 + 4j: the mean of curve j, 3 + 4j its standard error
    s += "set title '" + std::string(label) + "'\nplot for [j=0:" + std::to_string(bins.size() - 1) + "] '" + csv.string() +
         "' using 1:(column(2+4*j)):(column(3+4*j)) with yerrorlines pt 7 ps 0.6 title columnheader(2+4*j)\n";
  }
  // Inset of (a), as the paper's MRI image: a slice at mid height of the first run's final pack with
  // 5% tracer grains (every grain whose id is 0 mod 20: deterministic, spread through the pack).
  const std::string first = requested.at(0).at("id").get<std::string>();
  for (const auto& run : ctx.runs) {
    if (run.id != first) continue;
    const auto dir = ctx.results / "runs" / run.id;
    if (!std::filesystem::exists(dir / "state.h5")) break;
    const auto state = io::read_cell_checkpoint(dir / "state.h5");
    const auto& p = state.sim.particles;
    std::vector<render::SliceGrain> grains;
    for (std::size_t i = p.n_frozen; i < p.size(); ++i)
      grains.push_back({p.x[i].x, p.x[i].y, p.x[i].z, p.radius[i], p.id[i] % 20 == 0});
    const double r_out = nlohmann::json::parse(run.data.config_json).at("outer_radius").get<double>();
    const auto slice_png = ctx.work / "slice.png";
    io::write_png_rgba(slice_png, 500, 500, render::draw_slice(grains, 0.5 * run.H, r_out, 500));
    s += "set origin 0.1, 0.27\nset size 0.22, 0.3\nunset title\nunset xlabel\nunset ylabel\nunset logscale y\n"
         "unset key\nunset tics\nunset border\nunset grid\nset xrange [0:500]\nset yrange [0:500]\nset size ratio -1\n"
         "plot '" + slice_png.string() + "' binary filetype=png with rgbalpha notitle\n";
    break;
  }
  s += "unset multiplot\n";
  const std::string note = "set label 9 '" + error_bar_note(ctx, false) + "' at screen 0.99, screen 0.982 right font ',12'\n";
  render(ctx, note + s, "Fig. 2: omega(r) at several heights");
}

}  // namespace dem::app::figures
