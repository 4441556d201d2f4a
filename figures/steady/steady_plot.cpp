#include "steady/steady_plot.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/revision.hpp"
#include "io/text_file.hpp"
#include "plot/gnuplot.hpp"
#include "plot/gnuplot_scripts.hpp"
#include "plot/gnuplot_variables.hpp"
#include "plot/png_text.hpp"
#include "plot/table.hpp"

namespace dem::steady {

namespace fs = std::filesystem;

namespace {

// Sample `row`'s entry `col` of an observable, NaN where the run did not record it.
double value(const measure::ObservableColumn* c, std::size_t row, std::size_t col = 0) {
  return c && col < c->width ? c->values[row * c->width + col] : NAN;
}

}  // namespace

void draw_steady_plot(const SteadyPlotInput& in, const fs::path& png) {
  const measure::ObservableSeries& s = in.run->observables;
  fs::path script = png;
  script.replace_extension(".gp");
  if (s.samples() == 0 || !std::isfinite(s.drive_start_time)) {  // said in the picture, so every run has one
    plot::GnuplotVariables v;
    v.string("message", in.source + ": no time series recorded (output.observables_interval = 0, or a run of an older shear3d)");
    io::run_gnuplot(script, v.text + "unset border; unset tics; unset key\nset label 1 message at screen 0.5, screen 0.5 center\n"
                                     "plot [0:1] [0:1] NaN notitle\n",
                    {{"pngcairo size 1500,300 font 'DejaVu Sans,14'", png}});
    return;
  }
  const double t0 = s.drive_start_time;
  const double mobile = static_cast<double>(in.run->packing.mobile);

  // The series, time from the drive's start; omega as omega/Omega, energies per mobile grain.
  plot::Table t;
  t.header = {"time series of " + in.source + " (run.h5 /observables), drawn by shear3d " + code_revision(),
              "t: tau since the disk started; omega columns omega/Omega; ke_* m g d per mobile grain; drive_torque m g d; "
              "overlaps delta/d"};
  t.columns = {"t", "omega_0", "surface_omega_0.5Rs", "surface_omega_1Rs", "surface_omega_1.2Rs", "drive_torque",
               "ke_translational", "ke_rotational", "coordination", "contacts", "overlap_mean", "overlap_max"};
  const auto* w0 = s.find("omega_0");
  const auto* ring = s.find("surface_omega");
  const auto* torque = s.find("drive_torque");
  const auto* ke_t = s.find("ke_translational");
  const auto* ke_r = s.find("ke_rotational");
  const auto* z = s.find("coordination");
  const auto* contacts = s.find("contacts");
  const auto* mean = s.find("overlap_mean");
  const auto* max = s.find("overlap_max");
  for (std::size_t k = 0; k < s.samples(); ++k)
    t.add({s.time[k] - t0, value(w0, k) / in.omega, value(ring, k, 0) / in.omega, value(ring, k, 1) / in.omega,
           value(ring, k, 2) / in.omega, value(torque, k), value(ke_t, k) / mobile, value(ke_r, k) / mobile, value(z, k),
           value(contacts, k), value(mean, k), value(max, k)});
  fs::path csv = png;
  csv.replace_extension(".csv");
  io::write_text_atomically(csv, plot::to_csv(t));

  // The check's block means (omega_0 as omega/Omega, the torque), one row per block.
  plot::Table blocks;
  blocks.header = {"the steady-state check's block means over the averaging window (t: tau since the disk started)"};
  blocks.columns = {"t_omega_0", "omega_0", "t_drive_torque", "drive_torque"};
  for (int b = 0; b < analysis::kSteadyBlocks; ++b) {
    std::vector<double> row;
    for (const char* name : {"omega_0", "drive_torque"}) {
      double tb = NAN, vb = NAN;
      for (const auto& test : in.verdict.tests)
        if (test.name == name && static_cast<std::size_t>(b) < test.block_time.size())
          tb = test.block_time[b] - t0, vb = test.block_value[b] * (test.name == "omega_0" ? 1.0 / in.omega : 1.0);
      row.push_back(tb), row.push_back(vb);
    }
    blocks.add(row);
  }
  fs::path blocks_csv = png;
  blocks_csv.replace_extension(".blocks.csv");
  io::write_text_atomically(blocks_csv, plot::to_csv(blocks));

  plot::GnuplotVariables v;
  v.string("data", csv.string());
  v.string("blocks", blocks_csv.string());
  v.number("t_transient", s.average_start_time - t0);
  v.number("t_end", s.average_end_time - t0);
  char title[256];
  std::snprintf(title, sizeof title, "run %s: H = %.3g R_s, R_s = %.3g d: %s", in.run->run_id.c_str(), in.fill_height / in.split_radius,
                in.split_radius, in.verdict.verdict.c_str());
  v.string("title_text", title);
  v.string("caption", "shear3d, " + in.source + ": shaded = transient (discarded), white = averaging window; lines: the check's fitted trend");
  for (const auto& test : in.verdict.tests) {
    const std::string p = test.name == "omega_0" ? "w0" : "tq";
    const double scale = test.name == "omega_0" ? 1.0 / in.omega : 1.0;
    v.number(p + "_tested", test.tested ? 1.0 : 0.0);
    v.number(p + "_mean", test.mean * scale);
    v.number(p + "_slope", test.slope * scale);
    v.number(p + "_centre", test.t_centre - t0);
    char note[160];
    if (test.tested)
      std::snprintf(note, sizeof note, "trend over the averaging window: t = %+.2f (|t| > %.2f flags)%s", test.t,
                    analysis::kSteadyTCritical, test.flagged ? ": FLAGGED" : "");
    else
      std::snprintf(note, sizeof note, "trend untested: %s", test.reason.c_str());
    v.string(p + "_note", note);
  }
  const std::string body = std::string("# steady.png, drawn by shear3d ") + code_revision() + " (figures/steady/steady.gp after figures/plot/style.gp)\n" +
                           v.text + "\n" + std::string(plot::gnuplot_script("style")) + "\n" + std::string(plot::gnuplot_script("steady"));
  io::run_gnuplot(script, body, {{"pngcairo size 1500,1100 font 'DejaVu Sans,14'", png}});
  io::add_png_text(png, {{"Title", std::string("shear3d steady state: ") + title}, {"Software", std::string("shear3d ") + code_revision()},
                         {"Source", in.source}});
}

}  // namespace dem::steady
