#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <set>
#include <sstream>

#include "cli/batch.hpp"
#include "core/error.hpp"
#include "io/text_file.hpp"

namespace dem::app {

namespace fs = std::filesystem;

namespace {

double seconds_since_epoch(const fs::file_time_type& t) {
  const auto sys = std::chrono::file_clock::to_sys(t);
  return std::chrono::duration<double>(sys.time_since_epoch()).count();
}

}  // namespace

// A run is "done" if its run.h5 was written after the batch started, "reused" if it is older (the
// batch found it complete), "failed" if it left run.failed.txt, "interrupted" if it stopped with a
// checkpoint to resume, and "missing" if it never ran (make was stopped, or -k skipped it).
int summary_command(const SummaryArgs& a) {
  const auto plan = nlohmann::json::parse(io::read_text(a.plan));
  std::set<std::string> wanted;
  std::stringstream targets(a.targets);
  for (std::string t; std::getline(targets, t, ',');) {
    if (t == "all" || t == "runs" || t == "reproduce") {
      for (const auto& r : plan.at("runs")) wanted.insert(r.at("id").get<std::string>());
    } else if (plan.at("figures").contains(t)) {
      for (const auto& r : plan.at("figures").at(t)) wanted.insert(r.at("id").get<std::string>());
    }
  }
  int done = 0, reused = 0, failed = 0, interrupted = 0, missing = 0;
  for (const auto& r : plan.at("runs")) {
    const std::string id = r.at("id").get<std::string>();
    if (!wanted.count(id)) continue;
    const fs::path dir = r.at("dir").get<std::string>();
    std::string state;
    if (fs::exists(dir / "run.h5")) {
      state = seconds_since_epoch(fs::last_write_time(dir / "run.h5")) >= a.since ? "done" : "reused";
    } else if (fs::exists(dir / "run.failed.txt") || fs::exists(dir / "checkpoint.h5")) {
      state = fs::exists(dir / "run.failed.txt") ? "failed" : "interrupted (resumes)";
    } else {
      state = "missing";
    }
    (state == "done" ? done : state == "reused" ? reused : state == "missing" ? missing : state == "failed" ? failed : interrupted)++;
    fmt::print("  H = {:.3f} R_s  {}  {}\n", r.at("H_over_Rs").get<double>(), id, state);
  }
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  fmt::print("batch {}: {} runs done, {} reused, {} failed, {} missing{}; wall time {:.0f} s\n",
             plan.at("results").get<std::string>(), done, reused, failed, missing,
             interrupted ? fmt::format(", {} interrupted (repeat the command to resume)", interrupted) : "", now - a.since);
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
