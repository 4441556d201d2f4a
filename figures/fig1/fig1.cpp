// Fig. 1 of Cheng et al. (2006): surface flow against the filling height H.
// (a) omega_0 = omega(r = 0, h = H)/Omega: the surface bins on the axis (r < axis_radius), and the
//     amplitude A of the surface erf fit; (b) R_c/R_s: the radius of maximum shear rate (the paper's
//     definition, emphasised) and the centre of the erf fit, with Fenistein's law (dotted) and the Unger et
//     al. minimum-dissipation band (dashed, our solver); a dash-dot line at H = plot.H_star_line. Beside (a):
//     a schematic of the cell (rendered off screen) with the minimum-dissipation band at H = plot.inset_H.
// Drawn by fig1.gp.
#include "analysis/shear_band_theory.hpp"
#include "pipeline/registry.hpp"
#include "plot/png_text.hpp"
#include "render/cell_schematic.hpp"

namespace dem::app::figures {

namespace {

using spec::FigureSetting;
using spec::SettingKind;

void build_fig1(const FigureContext& ctx) {
  const double rs = ctx.split_radius;
  plot::Table sim;
  add_height_columns(sim);
  const std::vector<std::string> quantities = {"omega0_over_Omega", "amplitude", "R_c_over_Rs", "R_c_max_shear_over_Rs", "W_over_Rs"};
  for (const auto& q : quantities) add_pooled_columns(sim, q);
  for (const auto& run : ctx.runs) {
    std::vector<double> row = height_row(run);
    for (const auto& q : quantities) push_pooled(row, pooled(run, q));
    sim.add(row);
  }
  sim.header.push_back("each quantity: mean over realisations, _sem its standard error (their spread / sqrt(n)), _n realisations "
                       "with a value, _within the mean within-run (blocking) error; nan: no realisation has it (fit flagged)");
  sim.header.push_back("omega0: omega/Omega in the surface layer over r < axis_radius; amplitude: A of the surface erf fit");
  sim.header.push_back("R_c: centre of omega/Omega = A [1 + erf((R_c - r)/W)]/2; R_c_max_shear: maximum of -d omega/dr (no within-run error)");
  const auto sim_csv = write_table(ctx, ctx.name, sim);

  plot::Table theory;
  theory.columns = {"H_over_Rs", "Rc_fenistein", "Rc_unger"};
  theory.header.push_back("Fenistein et al. 2004: 1 - (H/R_s)^2.5; Unger et al. 2004: minimum of integral (H - z) r^2 ds (0: dome)");
  for (int i = 2; i <= 120; ++i) {
    const double h = 0.01 * i;
    theory.add({h, analysis::fenistein_rc(h), analysis::unger_band(h, 200).rc_over_rs});
  }
  const auto theory_csv = write_table(ctx, ctx.name + "_theory", theory);

  GnuplotVariables v;
  v.string("caption", caption_line(ctx, "error bars: standard error over realisations (x: one realisation)"));
  v.string("csv", sim_csv.string());
  v.string("theory_csv", theory_csv.string());
  height_axis_variables(ctx, v);
  v.number("H_star_line", number_setting(ctx, "plot", "H_star_line"));
  v.number("theory", flag_setting(ctx, "plot", "theory") ? 1 : 0);
  char axis[64];
  std::snprintf(axis, sizeof axis, "axis, r < %g d", ctx.runs.front().data.axis_radius);
  v.string("axis_title", axis);
  // The cell, with the minimum-dissipation band at H = inset_H (drawn beside (a), over no data).
  const double inset_h = number_setting(ctx, "plot", "inset_H");
  const auto band = analysis::unger_band(inset_h, 200).best;
  const double r_out = nlohmann::json::parse(ctx.runs.front().data.config_json).at("outer_radius").get<double>() / rs;
  const auto schematic = ctx.work / "schematic.png";
  if (flag_setting(ctx, "plot", "inset")) {
    io::write_png_rgba(schematic, 600, 300, render::draw_cell_schematic(inset_h, r_out, band.r, band.z, 600, 300));
    v.string("schematic", schematic.string());
  } else {
    v.string("schematic", "");
  }
  char inset_title[96];
  std::snprintf(inset_title, sizeof inset_title, "the cell at H = %g R_s", inset_h);
  v.string("schematic_title", inset_title);
  v.string("schematic_subtitle", "blue: the minimum-dissipation band");
  render(ctx, v, "Fig. 1: surface flow versus filling height");
}

std::vector<std::string> fig1_outputs(const nlohmann::json&) { return {"fig1.png", "fig1.pdf", "fig1.csv", "fig1_theory.csv"}; }

}  // namespace

FigureUnit fig1_unit() {
  std::vector<FigureSetting> s;
  s.push_back(setting_of("plot", "x", SettingKind::text, "\"H_m/R_s\"", "\"H/R_s\"",
               "the x axis: the measured free surface H_m (with its standard error) or the fill height asked H"));
  s.back().choices = {"H_m/R_s", "H/R_s"};
  s.push_back(setting_of("plot", "H_star_line", SettingKind::number, "0.6", "0.7", "R_s: where the vertical dash-dot line is drawn (the paper's H*)"));
  s.back().min = 0.0, s.back().max = 2.0;
  s.push_back(setting_of("plot", "theory", SettingKind::flag, "true", "false", "draw Fenistein's law and the Unger et al. minimum-dissipation R_c in (b)"));
  s.push_back(setting_of("plot", "inset", SettingKind::flag, "true", "false", "draw the schematic of the cell beside (a)"));
  s.push_back(setting_of("plot", "inset_H", SettingKind::number, "0.4", "0.8", "R_s: the fill height of the schematic and its minimum-dissipation band"));
  s.back().min = 0.05, s.back().max = 1.2;
  return {"fig1", build_fig1, s, fig1_outputs};
}

}  // namespace dem::app::figures
