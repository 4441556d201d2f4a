// Fig. 3 (lower panel): cross-sections (r, h) of omega/Omega for the figure's fill heights, rendered off
// screen (OSMesa) from the mean over realisations as filled bands in the paper's colours and limits, band boundaries drawn as contour
// lines, the fill height dashed, composited into gnuplot axes with a colour key.
#include <cmath>
#include <cstdio>

#include "apps/figures/builders.hpp"
#include "io/png_text.hpp"
#include "render/band_map.hpp"

namespace dem::app::figures {

namespace {
// The caption's colours, lowest band first: white, blue, green, yellow, orange, dark red.
const std::vector<render::Rgba> kColours = {{255, 255, 255, 255}, {49, 104, 196, 255}, {58, 160, 72, 255},
                                            {247, 224, 60, 255},  {245, 141, 30, 255}, {150, 20, 24, 255}};
const char* kNames[] = {"white", "blue", "green", "yellow", "orange", "dark red"};
}  // namespace

void build_fig3(const FigureContext& ctx) {
  const double rs = ctx.split_radius;
  std::vector<double> levels;
  for (const auto& v : ctx.plan.at("analysis").at("bands")) levels.push_back(v.get<double>());
  if (levels.size() != kColours.size() + 1) throw std::runtime_error(ctx.name + ": [analysis] bands needs 7 edges (6 bands)");
  double h_top = 0.0;
  for (const auto& run : ctx.runs) h_top = std::max(h_top, run.ensemble.at("field").at("h_edges").back().get<double>() / rs);
  plot::Table t;
  t.columns = {"panel", "H_over_Rs", "r_over_Rs", "h_over_Rs"};
  add_pooled_columns(t, "omega_over_Omega");
  t.columns.push_back("band");
  std::string s = "set multiplot layout 2,2 margins 0.1,0.98,0.21,0.93 spacing 0.12,0.17\n"
                  "set xrange [0:" + std::to_string(ctx.runs.front().data.r_edges.back() / rs) + "]\nset yrange [0:" +
                  std::to_string(h_top) + "]\nset xlabel 'r / R_s'\nset ylabel 'h / R_s'\nset tics out\n";
  int panel = 0;
  for (const auto& run : ctx.runs) {
    const auto& field = run.ensemble.at("field");
    const PooledBins pooled_field = pooled_bins(run, "field");
    const std::size_t n_r = field.at("n_r").get<std::size_t>();
    render::BandMap m;
    for (const auto& e : field.at("r_edges")) m.r_edges.push_back(e.get<double>() / rs);
    for (const auto& e : field.at("h_edges")) m.h_edges.push_back(e.get<double>() / rs);
    m.fill_height = run.H / rs;
    m.levels = levels;
    m.colours = kColours;
    for (std::size_t i = 0; i < pooled_field.mean.size(); ++i) {
      const double v = pooled_field.mean[i];  // the mean over realisations (NaN: no grains in any)
      m.ratio.push_back(v);
      const std::size_t ih = i / n_r, ir = i % n_r;
      std::vector<double> row{static_cast<double>(panel), run.H_over_Rs, 0.5 * (m.r_edges[ir] + m.r_edges[ir + 1]),
                              0.5 * (m.h_edges[ih] + m.h_edges[ih + 1])};
      push_pooled(row, {v, pooled_field.sem[i], pooled_field.within[i], pooled_field.n[i]});
      row.push_back(std::isnan(v) ? NAN : static_cast<double>(render::band_of(m, v)));
      t.add(row);
    }
    const int width = 800, height = std::max(100, static_cast<int>(std::lround(width * (m.h_edges.back() / m.r_edges.back()))));
    const auto map_png = ctx.work / ("map" + std::to_string(panel) + ".png");
    io::write_png_rgba(map_png, width, height, render::draw_band_map(m, width, height));
    char title[64];
    std::snprintf(title, sizeof title, "(%c) H = %.2f R_s", static_cast<char>('a' + panel), run.H_over_Rs);
    s += "set title '" + std::string(title) + "'\nplot '" + map_png.string() + "' binary filetype=png dx=" +
         std::to_string(m.r_edges.back() / width) + " dy=" + std::to_string(m.h_edges.back() / height) +
         " origin=(0,0) with rgbalpha notitle\n";
    ++panel;
    if (panel == 4) break;
  }
  // The colour key, under the panels.
  std::string key;
  for (std::size_t b = 0; b < kColours.size(); ++b) {
    const double x0 = 0.08 + 0.15 * static_cast<double>(b);
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "set object %zu rect from screen %.3f,0.015 to screen %.3f,0.045 fc rgb '#%02x%02x%02x' fs solid border lc rgb 'black'\n"
                  "set label %zu '%s [%g, %g]' at screen %.3f,0.06 font ',12'\n",
                  b + 1, x0, x0 + 0.03, kColours[b].r, kColours[b].g, kColours[b].b, b + 1, kNames[b], levels[b], levels[b + 1], x0);
    key += buf;
  }
  key += "set label 20 'maps: the mean over " + std::to_string(ctx.realisations) + " realisations (their standard error per bin: fig3.csv)' at screen 0.08, screen 0.092 left font ',12'\n";
  s = key + s + "unset multiplot\n";
  t.header.push_back("omega/Omega per (r, h) bin: mean over realisations, _sem its standard error, _n realisations with grains "
                     "there, _within the mean within-run error; band: index into the caption's bands [" + ctx.plan.at("analysis").at("bands").dump() + "]");
  write_table(ctx, ctx.name, t);
  render(ctx, s, "Fig. 3: cross-sections of omega/Omega");
}

}  // namespace dem::app::figures
