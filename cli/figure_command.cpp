#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "cli/batch.hpp"
#include "pipeline/registry.hpp"
#include "core/error.hpp"
#include "io/run_file_data.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace fs = std::filesystem;

// Gathers the runs a figure needs, with their analysis (omega_0, R_c, W, a, sigma), into <figure dir>/runs.json:
// each run file must exist, read, and carry the run id the plan named (so a figure never mixes in a run of
// other physics).
int figure_command(const std::string& figure_plan) {
  const auto plan = nlohmann::json::parse(io::read_text(figure_plan));
  nlohmann::json out;
  out["figure"] = plan.at("figure");
  out["title"] = plan.at("title");
  out["runs"] = nlohmann::json::array();
  for (const auto& r : plan.at("runs")) {
    const fs::path dir = fs::path(figure_plan).parent_path().parent_path() / "runs" / r.at("id").get<std::string>();
    const fs::path file = dir / "run.h5";
    const io::RunFileData d = io::read_run_file(file);
    if (d.run_id != r.at("id").get<std::string>())
      throw std::runtime_error(file.string() + " holds run " + d.run_id + ", the plan expects " + r.at("id").get<std::string>());
    const fs::path analysis = dir / "analysis.json";
    out["runs"].push_back({{"id", d.run_id}, {"H", r.at("H")}, {"H_over_Rs", r.at("H_over_Rs")}, {"file", file.string()},
                           {"initial", d.initial}, {"mobile", d.packing.mobile}, {"surface_height", d.packing.surface_height},
                           {"wall_s", d.wall_s},
                           {"analysis", fs::exists(analysis) ? nlohmann::json::parse(io::read_text(analysis)) : nlohmann::json()}});
  }
  // Draw it (if this figure has a builder), then mark it done: runs.json, written last, is one of the figure's
  // make targets (with every file it draws, all of one grouped rule), so a figure stopped half-way is redone.
  const std::string name = out["figure"].get<std::string>();
  if (const auto* unit = figures::figure_unit(name)) {
    unit->build(figures::load_figure(figure_plan));
    fmt::print("{}: wrote {}.png, {}.pdf and its CSV under {}\n", name, name, name, fs::path(figure_plan).parent_path().parent_path().string());
  }
  const fs::path target = fs::path(figure_plan).parent_path() / "runs.json";
  io::write_text_atomically(target, out.dump(2) + "\n");
  fmt::print("{}: {} runs gathered in {}\n", name, out["runs"].size(), target.string());
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
