// Fig. 3 (lower panel): cross-sections (r, h) of omega/Omega for the figure's fill heights, rendered off
// screen (OSMesa, render/band_map.hpp) from the mean over realisations: the field interpolated between
// bin centres, filled in the caption's bands and colours (analysis.bands, plot.colours), the iso-omega
// contours at the band edges, bins without data (or with fewer than analysis.min_grains grains) hatched,
// the fill height dashed; composited into gnuplot axes of true aspect ratio with a colour key (fig3.gp).
#include <cmath>
#include <cstdio>
#include <map>

#include "pipeline/registry.hpp"
#include "plot/png_text.hpp"
#include "render/band_map.hpp"

namespace dem::app::figures {

namespace {

// The colours a spec may name (or "#rrggbb"); the caption's six first.
const std::map<std::string, render::Rgba>& palette() {
  static const std::map<std::string, render::Rgba> p = {
      {"white", {255, 255, 255, 255}}, {"blue", {49, 104, 196, 255}},  {"green", {58, 160, 72, 255}},
      {"yellow", {247, 224, 60, 255}}, {"orange", {245, 141, 30, 255}}, {"dark red", {150, 20, 24, 255}},
      {"red", {220, 40, 40, 255}},     {"light blue", {150, 200, 240, 255}}, {"purple", {120, 60, 160, 255}},
      {"grey", {128, 128, 128, 255}},  {"black", {0, 0, 0, 255}}};
  return p;
}

render::Rgba colour_of(const std::string& name) {
  if (name.size() == 7 && name[0] == '#') {
    const auto hex = [&](int i) { return static_cast<std::uint8_t>(std::stoi(name.substr(static_cast<std::size_t>(i), 2), nullptr, 16)); };
    return {hex(1), hex(3), hex(5), 255};
  }
  return palette().at(name);
}

std::string hex_of(render::Rgba c) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

constexpr std::size_t kPanels = 4;

void build_fig3(const FigureContext& ctx) {
  const double rs = ctx.split_radius;
  std::vector<double> levels;
  for (const auto& x : setting(ctx, "analysis", "bands")) levels.push_back(x.get<double>());
  std::vector<std::string> names;
  std::vector<render::Rgba> colours;
  for (const auto& c : setting(ctx, "plot", "colours")) names.push_back(c.get<std::string>()), colours.push_back(colour_of(names.back()));
  const double min_grains = number_setting(ctx, "analysis", "min_grains");
  const bool fill_gaps = flag_setting(ctx, "analysis", "fill_gaps");
  const double max_sem = number_setting(ctx, "analysis", "max_sem");
  const bool contours = flag_setting(ctx, "plot", "contours");
  // The maps' top: the highest bin holding data in any panel, and a bin more (above it only no data).
  double h_top = 0.0;
  for (const auto& run : ctx.runs) {
    const auto& f = run.ensemble.at("field");
    const std::size_t n_r = f.at("n_r").get<std::size_t>();
    const auto mean = pooled_bins(run, "field").mean;
    const auto& edges = f.at("h_edges");
    for (std::size_t i = 0; i < mean.size(); ++i)
      if (std::isfinite(mean[i])) h_top = std::max(h_top, edges.at(std::min(edges.size() - 1, i / n_r + 2)).get<double>() / rs);
  }
  plot::Table t;
  t.columns = {"panel", "H_over_Rs", "r_over_Rs", "h_over_Rs"};
  add_pooled_columns(t, "omega_over_Omega");
  t.columns.push_back("grains");
  t.columns.push_back("band");
  t.columns.push_back("gap_filled");
  GnuplotVariables v;
  v.string("caption", caption_line(ctx, "maps: the mean over realisations (per-bin standard errors in fig3.csv)"));
  std::vector<std::string> maps, titles;
  int panel = 0;
  const int width = 800;
  const double r_max = ctx.runs.front().data.r_edges.back() / rs;
  const int height = std::max(100, static_cast<int>(std::lround(width * h_top / r_max)));
  for (const auto& run : ctx.runs) {
    if (panel == static_cast<int>(kPanels)) break;
    const auto& field = run.ensemble.at("field");
    const PooledBins pooled_field = pooled_bins(run, "field");
    const std::size_t n_r = field.at("n_r").get<std::size_t>();
    render::BandMap m;
    for (const auto& e : field.at("r_edges")) m.r_edges.push_back(e.get<double>() / rs);
    for (const auto& e : field.at("h_edges")) m.h_edges.push_back(e.get<double>() / rs);
    m.fill_height = run.H / rs;
    m.top = h_top;
    m.levels = levels;
    m.colours = colours;
    m.contours = contours;
    // Drawn: the mean over realisations where realisation 0 has at least min_grains grains per sample and
    // the standard error over realisations is at most max_sem (the axis bins, omega = v/r of a few grains,
    // are noise);
    // with fill_gaps, an empty bin between two drawn ones above and below (a layering gap: no grain
    // centre sits there, the grains around it span it) takes their mean.
    const std::size_t n_bins = pooled_field.mean.size(), n_h = n_bins / n_r;
    std::vector<double> drawn(n_bins, NAN);
    std::vector<int> filled(n_bins, 0);
    for (std::size_t i = 0; i < n_bins; ++i) {
      const double grains = i < run.data.count.size() ? run.data.count[i] : NAN;
      const double sem = pooled_field.sem[i];  // NaN with one realisation: no spread to judge
      if (std::isfinite(grains) && grains >= min_grains && !(sem > max_sem)) drawn[i] = pooled_field.mean[i];
    }
    if (fill_gaps) {
      const std::vector<double> before = drawn;
      for (std::size_t ih = 1; ih + 1 < n_h; ++ih)
        for (std::size_t ir = 0; ir < n_r; ++ir) {
          const std::size_t i = ih * n_r + ir;
          if (std::isnan(before[i]) && std::isfinite(before[i - n_r]) && std::isfinite(before[i + n_r]))
            drawn[i] = 0.5 * (before[i - n_r] + before[i + n_r]), filled[i] = 1;
        }
    }
    m.ratio = drawn;
    for (std::size_t i = 0; i < n_bins; ++i) {
      const std::size_t ih = i / n_r, ir = i % n_r;
      std::vector<double> row{static_cast<double>(panel), run.H_over_Rs, 0.5 * (m.r_edges[ir] + m.r_edges[ir + 1]),
                              0.5 * (m.h_edges[ih] + m.h_edges[ih + 1])};
      push_pooled(row, {pooled_field.mean[i], pooled_field.sem[i], pooled_field.within[i], pooled_field.n[i]});
      row.push_back(i < run.data.count.size() ? run.data.count[i] : NAN);
      row.push_back(std::isnan(drawn[i]) ? NAN : static_cast<double>(render::band_of(m, drawn[i])));
      row.push_back(filled[i]);
      t.add(row);
    }
    const auto map_png = ctx.work / ("map" + std::to_string(panel) + ".png");
    io::write_png_rgba(map_png, width, height, render::draw_band_map(m, width, height));
    maps.push_back(map_png.string());
    char title[64];
    std::snprintf(title, sizeof title, "(%c) H = %.2f R_s", static_cast<char>('a' + panel), run.H_over_Rs);
    titles.push_back(title);
    ++panel;
  }
  v.strings("maps", maps);
  v.strings("titles", titles);
  v.number("n_maps", static_cast<double>(maps.size()));
  v.number("r_max", r_max);
  v.number("h_top", h_top);
  v.number("dx", r_max / width);
  v.number("dy", h_top / height);
  std::vector<std::string> key_text, key_colour;
  for (std::size_t b = 0; b < colours.size(); ++b) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s [%g, %g]", names[b].c_str(), levels[b], levels[b + 1]);
    key_text.push_back(buf);
    key_colour.push_back(hex_of(colours[b]));
  }
  v.strings("key_text", key_text);
  v.strings("key_colour", key_colour);
  char sparse[96];
  std::snprintf(sparse, sizeof sparse, "no data (< %g grains, or s.e. > %g)", min_grains, max_sem);
  v.string("no_data_text", sparse);
  t.header.push_back("omega/Omega per (r, h) bin: mean over realisations, _sem its standard error, _n realisations with grains "
                     "there, _within the mean within-run error; grains: realisation 0's mean grains per bin per sample; band: index "
                     "into analysis.bands " + setting(ctx, "analysis", "bands").dump() + " (nan: drawn as no data); gap_filled: 1 where analysis.fill_gaps drew the mean of the bins above and below");
  write_table(ctx, ctx.name, t);
  render(ctx, v, "Fig. 3: cross-sections of omega/Omega", 1400, 1300);
}

std::vector<std::string> fig3_outputs(const nlohmann::json&) { return {"fig3.png", "fig3.pdf", "fig3.csv"}; }

}  // namespace

FigureUnit fig3_unit() {
  using spec::SettingKind;
  std::vector<spec::FigureSetting> s;
  s.push_back(setting_of("analysis", "bands", SettingKind::numbers, "[0, 0.00024, 0.0024, 0.024, 0.24, 0.84, 1]",
               "[0, 0.001, 0.01, 0.05, 0.3, 0.7, 1]", "the 7 ascending edges of the 6 bands of omega/Omega (the paper's caption)"));
  s.back().length = 7, s.back().ascending = true, s.back().min = 0.0, s.back().max = 1.0;
  s.push_back(setting_of("analysis", "fill_gaps", SettingKind::flag, "true", "false",
               "draw an empty bin between two drawn bins above and below (a layering gap) as their mean"));
  s.push_back(setting_of("analysis", "max_sem", SettingKind::number, "0.25", "0.05",
               "a bin whose standard error over realisations (in omega/Omega) exceeds this is drawn as no data"));
  s.back().min = 0.0;
  s.push_back(setting_of("analysis", "min_grains", SettingKind::number, "0.5", "3",
               "a bin whose mean grain count per sample (realisation 0) is below this is drawn as no data"));
  s.back().min = 0.0;
  s.push_back(setting_of("plot", "colours", SettingKind::texts, "[\"white\", \"blue\", \"green\", \"yellow\", \"orange\", \"dark red\"]",
               "[\"white\", \"light blue\", \"green\", \"yellow\", \"orange\", \"red\"]", "the 6 bands' colours, lowest first: a name or \"#rrggbb\""));
  s.back().length = 6;
  for (const auto& [name, c] : palette()) s.back().choices.push_back(name);
  s.back().choices.push_back("#rrggbb");
  s.push_back(setting_of("plot", "contours", SettingKind::flag, "true", "false", "draw the iso-omega contours at the band edges"));
  return {"fig3", build_fig3, s, fig3_outputs};
}

}  // namespace dem::app::figures
