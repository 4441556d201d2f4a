#include "pipeline/figure_context.hpp"

#include <algorithm>
#include <cmath>

#include "pipeline/json_numbers.hpp"
#include "plot/gnuplot_scripts.hpp"
#include "core/revision.hpp"
#include "plot/gnuplot.hpp"
#include "plot/pdf_info.hpp"
#include "plot/png_text.hpp"
#include "io/text_file.hpp"

namespace dem::app::figures {

namespace fs = std::filesystem;

FigureContext load_figure(const fs::path& figure_plan) {
  FigureContext ctx;
  ctx.plan = nlohmann::json::parse(io::read_text(figure_plan));
  ctx.name = ctx.plan.at("figure").get<std::string>();
  ctx.work = figure_plan.parent_path();
  ctx.results = ctx.work.parent_path();
  ctx.split_radius = ctx.plan.at("split_radius").get<double>();
  ctx.realisations = ctx.plan.value("realisations", 1);
  ctx.analysis = ctx.plan.value("analysis", nlohmann::json::object());
  ctx.plot = ctx.plan.value("plot", nlohmann::json::object());
  ctx.paper = ctx.plan.value("paper", nlohmann::json::object());
  ctx.preset = ctx.plan.at("preset").get<std::string>();
  std::string ids;
  for (const auto& h : ctx.plan.at("heights")) {
    FigureRun run;
    run.H = h.at("H").get<double>();
    run.H_over_Rs = h.at("H_over_Rs").get<double>();
    run.label = h.at("label").get<std::string>();
    for (const auto& id : h.at("runs")) run.ids.push_back(id.get<std::string>());
    run.id = run.ids.at(0);
    const fs::path dir = ctx.results / "runs" / run.id;  // this tree's runs, wherever the plan was made
    run.data = io::read_run_file(dir / "run.h5");
    if (run.data.run_id != run.id)
      throw std::runtime_error((dir / "run.h5").string() + " holds run " + run.data.run_id + ", the plan expects " + run.id);
    run.ensemble = nlohmann::json::parse(io::read_text(ctx.results / h.at("ensemble").get<std::string>()));
    run.omega = nlohmann::json::parse(run.data.config_json).at("omega").get<double>();
    for (const auto& id : run.ids) ids += (ids.empty() ? "" : " ") + id;
    ctx.runs.push_back(std::move(run));
  }
  if (ctx.runs.empty()) throw std::runtime_error(figure_plan.string() + ": the figure has no runs");
  std::sort(ctx.runs.begin(), ctx.runs.end(), [](const FigureRun& a, const FigureRun& b) { return a.H < b.H; });
  ctx.provenance = {"shear3d " + ctx.name + ": " + ctx.plan.at("title").get<std::string>(),
                    "preset " + ctx.plan.at("preset").get<std::string>() + ", R_s = " + std::to_string(ctx.split_radius) + " d, " +
                        std::to_string(ctx.realisations) + " realisation(s) per fill height",
                    "runs " + ids, std::string("code revision ") + code_revision()};
  return ctx;
}

fs::path write_table(const FigureContext& ctx, const std::string& file, plot::Table table) {
  table.header.insert(table.header.begin(), ctx.provenance.begin(), ctx.provenance.end());
  const fs::path path = ctx.results / (file + ".csv");
  io::write_text_atomically(path, plot::to_csv(table));
  return path;
}

const nlohmann::json& setting(const FigureContext& ctx, const std::string& section, const std::string& key) {
  const nlohmann::json& sec = section == "analysis" ? ctx.analysis : section == "plot" ? ctx.plot : ctx.paper;
  if (!sec.contains(key))
    throw std::runtime_error(ctx.name + ": the plan has no setting " + section + "." + key + " (re-plan: shear3d plan)");
  return sec.at(key);
}
double number_setting(const FigureContext& ctx, const std::string& section, const std::string& key) {
  return setting(ctx, section, key).get<double>();
}
bool flag_setting(const FigureContext& ctx, const std::string& section, const std::string& key) {
  return setting(ctx, section, key).get<bool>();
}
std::string text_setting(const FigureContext& ctx, const std::string& section, const std::string& key) {
  return setting(ctx, section, key).get<std::string>();
}

void height_axis_variables(const FigureContext& ctx, GnuplotVariables& v) {
  const bool measured = text_setting(ctx, "plot", "x") == "H_m/R_s";
  v.number("x_max", height_axis_max(ctx));
  v.number("xcol", measured ? 2 : 1);  // add_height_columns: 1 the asked H, 2 and 3 H_m and its error
  v.number("xerr", measured ? 3 : 0);
  v.string("x_label", measured ? "H_m / R_s (measured free surface)" : "H / R_s (fill height asked)");
}

double height_axis_max(const FigureContext& ctx) {
  double top = 1.2;
  for (const auto& run : ctx.runs) top = std::max(top, std::ceil(10.0 * 1.05 * run.H_over_Rs) / 10.0);
  return top;
}

std::string caption_line(const FigureContext& ctx, const std::string& extra) {
  char rs[32];
  std::snprintf(rs, sizeof rs, "%g", ctx.split_radius);
  return std::string("shear3d, preset ") + ctx.preset + ": R_s = " + rs + " d (paper: 29.2 d), " + std::to_string(ctx.runs.size()) +
         " heights x " + std::to_string(ctx.realisations) + " realisations; " + (extra.empty() ? "error bars: standard error over realisations" : extra);
}


void render(const FigureContext& ctx, const GnuplotVariables& vars, const std::string& title, int width_px, int height_px) {
  const fs::path png = ctx.results / (ctx.name + ".png"), pdf = ctx.results / (ctx.name + ".pdf");
  const std::string script = "# " + ctx.name + ", drawn by shear3d " + code_revision() + " (figures/" + ctx.name + "/" + ctx.name +
                             ".gp after figures/plot/style.gp); rerun with gnuplot -e \"set terminal pngcairo; set output 'x.png'\" this file\n" +
                             "set datafile separator ','\nset datafile commentschars '#'\n" + vars.text + "\n" +
                             std::string(plot::gnuplot_script("style")) + "\n" + std::string(plot::gnuplot_script(ctx.name));
  io::run_gnuplot(ctx.work / (ctx.name + ".gp"), script,
                  {{"pngcairo size " + std::to_string(width_px) + "," + std::to_string(height_px) + " font 'DejaVu Sans,18' linewidth 2", png},
                   {"pdfcairo size 7in," + std::to_string(7.0 * height_px / width_px) + "in font 'DejaVu Sans,9'", pdf}});
  io::add_png_text(png, {{"Title", title}, {"Software", std::string("shear3d ") + code_revision()},
                         {"Source", ctx.provenance[1] + "; " + ctx.provenance[2]}, {"Comment", ctx.provenance[0]}});
  io::set_pdf_info(pdf, {{"Title", title}, {"Creator", std::string("shear3d ") + code_revision()},
                         {"Subject", ctx.provenance[1]}, {"Keywords", ctx.provenance[2]}, {"Author", "shear3d"}});
}

Pooled pooled(const FigureRun& run, const std::string& quantity) {
  const auto& numbers = run.ensemble.at("numbers");
  if (!numbers.contains(quantity)) throw std::runtime_error("ensemble " + run.label + " has no number '" + quantity + "'");
  const auto& q = numbers.at(quantity);
  return {number_or_nan(q.at("mean")), number_or_nan(q.at("sem")), number_or_nan(q.at("within")), number_or_nan(q.at("n"))};
}

PooledBins pooled_bins(const FigureRun& run, const std::string& which) {
  const auto& j = which == "field" ? run.ensemble.at("field") : run.ensemble.at("profiles").at(which);
  PooledBins b;
  if (j.contains("x")) b.x = numbers_of(j.at("x"));
  b.mean = numbers_of(j.at("mean")), b.sem = numbers_of(j.at("sem")), b.within = numbers_of(j.at("within"));
  b.n = numbers_of(j.at("n"));
  return b;
}

void add_pooled_columns(plot::Table& table, const std::string& name) {
  for (const char* suffix : {"", "_sem", "_n", "_within"}) table.columns.push_back(name + suffix);
}

void push_pooled(std::vector<double>& row, const Pooled& p) {
  row.insert(row.end(), {p.mean, p.sem, p.n, p.within});
}

void add_height_columns(plot::Table& table) {
  table.columns = {"H_over_Rs"};
  add_pooled_columns(table, "H_measured_over_Rs");
  table.header.push_back("H_over_Rs: the fill height asked (mobile centres above it were cut); H_measured_over_Rs: the free "
                         "surface H_m, where the packing fraction falls to half its bulk value, pooled over realisations "
                         "(both from the tops of the bottom grains)");
}

std::vector<double> height_row(const FigureRun& run) {
  std::vector<double> row{run.H_over_Rs};
  push_pooled(row, pooled(run, "H_measured_over_Rs"));
  return row;
}

}  // namespace dem::app::figures
