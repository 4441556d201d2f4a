#include "cli/accuracy/plot.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli/accuracy/names.hpp"
#include "core/revision.hpp"
#include "plot/gnuplot.hpp"
#include "plot/pdf_info.hpp"
#include "plot/png_text.hpp"
#include "io/text_file.hpp"

namespace dem::app::accuracy {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> colours = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666",
                                          "#1f78b4", "#b2182b", "#000000"};

// The points of the plot (accuracy.dat) and the ranges of its axes.
struct PlotData {
  std::string text;  // one block per (observable, knob): cpu_min |dev| err; blocks separated for `index`
  std::vector<std::vector<int>> block;  // per observable and knob, its block; the observable's front follows the last
  int blocks = 0;
  std::vector<double> ymin, ymax;  // per observable
  double xmin = INFINITY, xmax = 0;
};

// Where a preset is drawn: its estimated CPU minutes (for H*: its sweep's), NaN if unknown.
double mark_x(const nlohmann::json& m, bool sweep) {
  const auto& x = m.at(sweep ? "estimated_sweep_cpu_s" : "estimated_cpu_s");
  return x.is_number() ? x.get<double>() / 60.0 : NAN;
}

PlotData plot_data(const nlohmann::json& plan, const Results& res, const std::vector<std::string>& knob_names) {
  const auto& observables = plan.at("observables");
  const std::size_t nobs = observables.size();
  const auto& rows = res.rows;
  const auto& dev = res.dev;
  const auto& err = res.err;
  PlotData d;
  d.block.resize(nobs);
  d.ymin.assign(nobs, INFINITY), d.ymax.assign(nobs, 0.0);
  for (std::size_t q = 0; q < nobs; ++q) {
    for (std::size_t k = 0; k < knob_names.size(); ++k) {
      d.text += fmt::format("# {} {}\n", observables[q].at("name").get<std::string>(), knob_names[k]);
      int points = 0;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        if (rows[i].knob->at("name") != knob_names[k] || !std::isfinite(dev[i][q]) || reference_of(rows, rows[i], observables[q]) == &rows[i]) continue;
        const double x = rows[i].cost_s(observables[q]) / 60.0, y = std::fabs(dev[i][q]);
        if (!(y > 0) || !(x > 0)) continue;
        d.text += fmt::format("{} {} {}\n", x, y, err[i][q]);
        d.ymin[q] = std::min(d.ymin[q], y), d.ymax[q] = std::max(d.ymax[q], y + (std::isfinite(err[i][q]) ? err[i][q] : 0.0));
        d.xmin = std::min(d.xmin, x), d.xmax = std::max(d.xmax, x);
        ++points;
      }
      if (points == 0) d.text += "nan nan nan\n";
      d.text += "\n\n";
      d.block[q].push_back(d.blocks++);
    }
    const auto& front = res.fronts.at(observables[q].at("name").get<std::string>());
    d.text += fmt::format("# front {}\n", observables[q].at("name").get<std::string>());
    for (const auto& i : front) {
      const std::size_t r = i.get<std::size_t>();
      d.text += fmt::format("{} {}\n", rows[r].cost_s(observables[q]) / 60.0, std::fabs(dev[r][q]) + err[r][q]);
    }
    if (front.empty()) d.text += "nan nan\n";
    d.text += "\n\n";
    ++d.blocks;
  }
  if (!std::isfinite(d.xmin)) d.xmin = 0.1, d.xmax = 10;
  // Presets within a decade of the rows are drawn at their cost (for H*: their sweep's); costlier ones are
  // named at the right edge.
  const double row_xmax = d.xmax;
  for (const auto& m : res.marks)
    for (const bool sweep : {false, true})
      if (const double x = mark_x(m, sweep); std::isfinite(x) && x <= 10.0 * row_xmax) d.xmin = std::min(d.xmin, x), d.xmax = std::max(d.xmax, x);
  return d;
}

// A gnuplot double-quoted string (its \n breaks the line).
std::string quoted(const std::string& t) {
  std::string out;
  for (const char c : t) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out;
}

// The gnuplot script: a panel per observable, plotting the blocks of `dat`.
std::string gnuplot_script(const nlohmann::json& plan, const Results& res, const std::vector<std::string>& knob_names,
                           const PlotData& d, const fs::path& dat) {
  const auto& observables = plan.at("observables");
  const std::size_t nobs = observables.size();
  const int cols = nobs > 4 ? 3 : 2, lines = static_cast<int>((nobs + cols - 1) / cols);
  std::string gp = fmt::format("set multiplot layout {},{} margins 0.06,0.98,0.07,0.815 spacing 0.07,0.13 title \"{}: |deviation from "
                               "the knob's reference| against CPU time\\n{{/*0.75 base preset {}; error bars: combined standard errors; "
                               "black: the Pareto front of |dev| + err; red dashed: the stated tolerance; dotted: presets at their estimated cost}}\" font ',16'\n"
                               "set logscale xy\nset grid lc rgb '#dddddd'\nset xrange [{}:{}]\nset format y '10^{{%L}}'\n"
                               "set xlabel 'CPU time of the row (core-minutes)'\n"
                               "set key horizontal maxrows 1 maxcols 12 at screen 0.5, screen 0.885 center center font ',13' samplen 1.5 width -1\n",
                               lines, cols, quoted(plan.at("title").get<std::string>()), quoted(plan.at("base").get<std::string>()),
                               d.xmin / 1.5, d.xmax * 1.5);
  for (std::size_t q = 0; q < nobs; ++q) {
    gp += fmt::format("set ylabel '|{{/Symbol D}} {}|'\nunset arrow\nunset label\n", display(observables[q].at("name")).first);
    // The stated tolerance as a dashed line, inside the y range.
    const std::string name = observables[q].at("name").get<std::string>();
    const double tol = res.tolerance.contains(name) ? res.tolerance.at(name).get<double>() : NAN;
    double lo = d.ymin[q] / 3.0, hi = d.ymax[q] * 2.0;
    if (std::isfinite(tol) && std::isfinite(d.ymin[q])) lo = std::min(lo, tol / 2.0), hi = std::max(hi, tol * 2.0);
    if (std::isfinite(d.ymin[q])) gp += fmt::format("set yrange [{}:{}]\n", lo, hi);
    else gp += "set yrange [1e-3:1]\nset label 'no deviation measured' at graph 0.5, graph 0.5 center\n";
    if (std::isfinite(tol))
      gp += fmt::format("set arrow from graph 0,first {0} to graph 1,first {0} nohead dt 2 lw 1.2 lc rgb '#cc0000'\n"
                        "set label 'tolerance {0:g}' at graph 0.02,first {1} left font ',10' tc rgb '#cc0000'\n", tol, tol * 1.15);
    int mi = 0;
    std::string beyond;
    for (const auto& m : res.marks) {
      const double x = mark_x(m, observables[q].at("sweep").get<bool>());
      if (!std::isfinite(x)) continue;
      if (x > d.xmax * 1.5) {
        beyond += fmt::format("{}{} about {:.0f}", beyond.empty() ? "" : ", ", m.at("name").get<std::string>(), x);
        continue;
      }
      // named just above the frame, clear of the data
      gp += fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead dt 3 lc rgb '#888888'\nset label '{1}' at {0},graph 1 offset 0,{2} center font ',10' tc rgb '#555555'\n",
                        x, escape_gnuplot(m.at("name").get<std::string>()), 0.5 + 0.8 * (mi++ % 2));
    }
    if (!beyond.empty()) gp += fmt::format("set label 'off the axis: {} core-min' at graph 0.98, graph 0.05 right font ',10' tc rgb '#555555'\n", escape_gnuplot(beyond));
    gp += "plot ";
    for (std::size_t k = 0; k < knob_names.size(); ++k)
      gp += fmt::format("'{}' index {} using 1:2:3 with yerrorbars pt {} ps 1.1 lc rgb '{}' title '{}', ", dat.string(), d.block[q][k],
                        static_cast<int>(k % 13) + 1, colours[k % colours.size()], q == 0 ? escape_gnuplot(knob_names[k]) : "");
    gp += fmt::format("'{}' index {} using 1:2 with lines lw 1.5 lc rgb 'black' title '{}'\n", dat.string(), d.block[q].back() + 1,
                      q == 0 ? "front" : "");
  }
  gp += "unset multiplot\n";
  return gp;
}

}  // namespace

void write_plot(const nlohmann::json& plan, const Results& res, const fs::path& R) {
  std::vector<std::string> knob_names;
  for (const auto& k : plan.at("knobs")) knob_names.push_back(k.at("name").get<std::string>());
  const PlotData d = plot_data(plan, res, knob_names);
  const fs::path dat = R / "accuracy.dat";
  io::write_text_atomically(dat, d.text);
  const std::string gp = gnuplot_script(plan, res, knob_names, d, dat);
  const fs::path png = R / "accuracy.png", pdf = R / "accuracy.pdf";
  io::run_gnuplot(R / "accuracy.gp", gp,
                  {{"pngcairo size 2000,1200 font 'Helvetica,16' linewidth 1.5", png}, {"pdfcairo size 12in,7.2in font 'Helvetica,10'", pdf}});
  io::add_png_text(png, {{"Title", plan.at("title").get<std::string>()}, {"Software", std::string("shear3d ") + code_revision()},
                         {"Source", plan.at("spec").get<std::string>()}});
  io::set_pdf_info(pdf, {{"Title", plan.at("title").get<std::string>()}, {"Creator", std::string("shear3d ") + code_revision()},
                         {"Subject", plan.at("spec").get<std::string>()}, {"Author", "shear3d"}});
}

}  // namespace dem::app::accuracy
