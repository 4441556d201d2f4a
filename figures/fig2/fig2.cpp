// Fig. 2: omega(r)/Omega at several heights h for two fill heights (the paper: H = 0.4 R_s with
// h = 0.19, 0.50, 0.85 H; H = 0.88 R_s with h = 0.11, 0.23, 0.30, 0.43, 0.70 H), on a log scale
// (plot.log_y). Each curve is the height bin of the averaged field that contains h: the mean over
// realisations, with their standard error as error bars; r = R_s is marked (plot.R_s_line). Inset of (a),
// as the paper's MRI image: a slice at mid height of the first run's final pack with 5% tracer grains.
// Drawn by fig2.gp.
#include <cmath>

#include "pipeline/registry.hpp"
#include "spec/figure_spec.hpp"
#include "io/checkpoint_grains.hpp"
#include "plot/png_text.hpp"
#include "render/slice_view.hpp"

namespace dem::app::figures {

namespace {

void build_fig2(const FigureContext& ctx) {
  const auto& fractions = setting(ctx, "analysis", "h_over_H");
  const auto& requested = ctx.plan.at("requested");
  if (fractions.size() != requested.size())
    throw std::runtime_error(ctx.plan.value("spec", ctx.name) + ": analysis.h_over_H has " + std::to_string(fractions.size()) +
                             " lists of heights, [runs] fill_heights " + std::to_string(requested.size()) + " panels");
  GnuplotVariables v;
  v.string("caption", caption_line(ctx));
  v.number("n_panels", static_cast<double>(requested.size()));
  std::vector<std::string> csvs, titles;
  std::vector<double> curves;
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
    const auto csv = write_table(ctx, ctx.name + static_cast<char>('a' + panel), t);
    char label[96];
    std::snprintf(label, sizeof label, "(%c) H = %.2f R_s", static_cast<char>('a' + panel), run->H_over_Rs);
    csvs.push_back(csv.string());
    titles.push_back(label);
    curves.push_back(static_cast<double>(bins.size()));
  }
  v.strings("csvs", csvs);
  v.strings("titles", titles);
  v.numbers("curves", curves);
  v.number("log_y", flag_setting(ctx, "plot", "log_y") ? 1 : 0);
  v.number("R_s_line", flag_setting(ctx, "plot", "R_s_line") ? 1 : 0);
  v.number("r_max", ctx.runs.front().data.r_edges.back() / ctx.split_radius);
  v.string("slice", "");
  // Inset of (a): a slice at mid height of the first run's final pack, 5% of the grains (ids 0 mod 20) as tracers.
  const std::string first = requested.at(0).at("id").get<std::string>();
  for (const auto& run : ctx.runs) {
    if (run.id != first) continue;
    const auto dir = ctx.results / "runs" / run.id;
    if (!std::filesystem::exists(dir / "state.h5")) break;
    std::vector<render::SliceGrain> grains;
    for (const auto& g : io::read_checkpoint_mobile_grains(dir / "state.h5"))
      grains.push_back({g.x, g.y, g.z, g.radius, g.id % 20 == 0});
    const double r_out = nlohmann::json::parse(run.data.config_json).at("outer_radius").get<double>();
    const auto slice_png = ctx.work / "slice.png";
    io::write_png_rgba(slice_png, 500, 500, render::draw_slice(grains, 0.5 * run.H, r_out, 500));
    if (flag_setting(ctx, "plot", "inset")) v.string("slice", slice_png.string());
    break;
  }
  render(ctx, v, "Fig. 2: omega(r) at several heights");
}

std::vector<std::string> fig2_outputs(const nlohmann::json& plan) {
  std::vector<std::string> out = {"fig2.png", "fig2.pdf"};
  for (std::size_t p = 0; p < plan.at("requested").size(); ++p) out.push_back(std::string("fig2") + static_cast<char>('a' + p) + ".csv");
  return out;
}

}  // namespace

FigureUnit fig2_unit() {
  using spec::SettingKind;
  std::vector<spec::FigureSetting> s;
  s.push_back(setting_of("analysis", "h_over_H", SettingKind::number_lists, "[[0.19, 0.5, 0.85], [0.11, 0.23, 0.3, 0.43, 0.7]]",
               "[[0.3, 0.6], [0.2, 0.5]]", "per panel ([runs] fill_heights), the heights h/H of the curves: each the field's height bin holding h"));
  s.back().min = 0.0, s.back().max = 1.0;
  s.push_back(setting_of("plot", "log_y", spec::SettingKind::flag, "true", "false", "omega/Omega on a logarithmic axis (from 10^-4) or a linear one"));
  s.push_back(setting_of("plot", "R_s_line", spec::SettingKind::flag, "true", "false", "mark r = R_s, the split, with a vertical line"));
  s.push_back(setting_of("plot", "inset", spec::SettingKind::flag, "true", "false", "draw the slice of the first panel's final pack with tracers in (a)"));
  return {"fig2", build_fig2, s, fig2_outputs};
}

}  // namespace dem::app::figures
