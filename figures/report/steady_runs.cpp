#include "report/steady_runs.hpp"

#include <fmt/core.h>

#include <filesystem>

#include "analysis/steady_state.hpp"
#include "io/text_file.hpp"

namespace dem::app {

SteadyRuns steady_runs(const nlohmann::json& plan) {
  namespace fs = std::filesystem;
  SteadyRuns out;
  int steady = 0, untested = 0, missing = 0;
  nlohmann::json flagged = nlohmann::json::array();
  std::string rows;
  for (const auto& r : plan.at("runs")) {
    const fs::path analysis = fs::path(r.at("dir").get<std::string>()) / "analysis.json";
    if (!fs::exists(analysis)) {
      ++missing;
      continue;
    }
    const auto j = nlohmann::json::parse(io::read_text(analysis));
    if (!j.contains("steady_state")) {
      ++untested;
      continue;
    }
    const auto& s = j.at("steady_state");
    const std::string verdict = s.at("verdict").get<std::string>();
    if (verdict == "steady") ++steady;
    else if (verdict == "untested") ++untested;
    else {
      const double h = r.at("H_over_Rs").get<double>();
      const std::string id = r.at("id").get<std::string>();
      flagged.push_back({{"id", id}, {"H_over_Rs", h}, {"realisation", r.value("realisation", 0)}, {"line", s.at("line")}});
      std::string line = s.at("line").get<std::string>(), cell;
      for (const char c : line) cell += c == '|' ? std::string("\\|") : std::string(1, c);  // a table cell
      rows += fmt::format("| {:.3f} | {} | `{}` | {} |\n", h, r.value("realisation", 0), id, cell);
    }
  }
  const int n = static_cast<int>(plan.at("runs").size());
  out.summary = {{"runs", n}, {"steady", steady}, {"not_steady", flagged.size()}, {"untested", untested}, {"missing", missing}, {"flagged", flagged}};
  out.markdown = fmt::format(
      "\n## Steady state\n\nEach run's omega_0(t) and disk torque (run.h5 /observables) tested for a trend: {} "
      "(figures/analysis/steady_state.hpp). Each run's time series are drawn in RUN/steady.png.\n\n"
      "{} of {} runs steady, {} not steady, {} untested{}.\n",
      analysis::steady_test_text(), steady, n, flagged.size(), untested, missing ? fmt::format(", {} not analysed", missing) : "");
  if (!flagged.empty())
    out.markdown += "\n| H/R_s | realisation | run | verdict and trends |\n|---|---|---|---|\n" + rows +
                    "\nTheir numbers are in the figures as they are: a flagged run's averages still carry its drift.\n";
  return out;
}

}  // namespace dem::app
