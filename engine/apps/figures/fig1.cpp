// Fig. 1 of Cheng et al. (2006): surface flow against the filling height H.
// (a) omega_0 = omega(r = 0, h = H)/Omega: the surface bins on the axis (r < axis_radius), and the
//     amplitude of the surface erf fit; (b) R_c/R_s: the centre of the erf fit and the radius of maximum
//     shear rate (the paper's definition), with Fenistein's law (dotted) and the Unger et al.
//     minimum-dissipation band (dashed, our solver); the dash-dot line marks H = 0.6 R_s. Inset: a schematic
//     of the cell (rendered off screen) with the minimum-dissipation band at H = 0.4 R_s.
#include "analysis/shear_band_theory.hpp"
#include "apps/figures/builders.hpp"
#include "io/png_text.hpp"
#include "render/cell_schematic.hpp"

namespace dem::app::figures {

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
  const std::string csv = sim_csv.string();

  plot::Table theory;
  theory.columns = {"H_over_Rs", "Rc_fenistein", "Rc_unger"};
  theory.header.push_back("Fenistein et al. 2004: 1 - (H/R_s)^2.5; Unger et al. 2004: minimum of integral (H - z) r^2 ds (0: dome)");
  for (int i = 2; i <= 120; ++i) {
    const double h = 0.01 * i;
    theory.add({h, analysis::fenistein_rc(h), analysis::unger_band(h, 200).rc_over_rs});
  }
  const auto theory_csv = write_table(ctx, ctx.name + "_theory", theory);

  const std::string s = "set multiplot layout 2,1\n"
                        "set xrange [0:1.2]\nset grid lc rgb '#dddddd'\nset key top right\n"
                        "set arrow 1 from 0.6, graph 0 to 0.6, graph 1 nohead dt 4 lc rgb 'black'\n"
                        "set ylabel '{/Symbol w}_0 / {/Symbol W}'\nset yrange [-0.1:1.65]\nset ytics -0.2,0.2,1.2\nset format x ''\n"
                        "set label 1 '(a)' at graph 0.02, graph 0.9\n"
                        "plot " + pooled_plot(csv, 6, "pt 7 ps 1.2", "lc rgb '#b2182b'", "axis, r < 1 d") + ", \\\n     " +
                        pooled_plot(csv, 10, "pt 6 ps 1.2", "lc rgb '#2166ac'", "erf amplitude") + "\n"
                        "set format x '%g'\nset xlabel 'H_m / R_s (measured free surface)'\nset ylabel 'R_c / R_s'\nset yrange [0:1.1]\nset ytics auto\n"
                        "set label 1 '(b)' at graph 0.02, graph 0.9\nset key bottom left\n"
                        "plot " + pooled_plot(csv, 14, "pt 7 ps 1.2", "lc rgb '#b2182b'", "erf centre") + ", \\\n     " +
                        pooled_plot(csv, 18, "pt 4 ps 1.2", "lc rgb '#1b7837'", "max. shear rate") + ", \\\n"
                        "     '" + theory_csv.string() + "' using 1:2 with lines dt 3 lc rgb 'black' title 'Fenistein et al.', \\\n"
                        "     '' using 1:3 with lines dt 2 lc rgb '#555555' title 'Unger et al. (min. dissipation)'\n"
                        "";
  // Inset of (b): the cell, with the minimum-dissipation band at H = 0.4 R_s.
  const auto band = analysis::unger_band(0.4, 200).best;
  const double r_out = nlohmann::json::parse(ctx.runs.front().data.config_json).at("outer_radius").get<double>() / rs;
  const auto schematic = ctx.work / "schematic.png";
  io::write_png_rgba(schematic, 600, 300, render::draw_cell_schematic(0.4, r_out, band.r, band.z, 600, 300));
  const std::string inset = "set origin 0.33, 0.8\nset size 0.3, 0.15\nunset title\nunset xlabel\nunset ylabel\nunset key\n"
                            "unset tics\nunset border\nunset grid\nunset arrow\nunset label\nset xrange [0:600]\nset yrange [0:300]\n"
                            "plot '" + schematic.string() + "' binary filetype=png with rgbalpha notitle\nunset multiplot\n";
  // Which error the bars are: said under the plot.
  const std::string note = "set label 9 '" + error_bar_note(ctx, true) + "' at screen 0.99, screen 0.982 right font ',12'\n";
  render(ctx, note + s + inset, "Fig. 1: surface flow versus filling height");
}

}  // namespace dem::app::figures
