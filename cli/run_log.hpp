// RUN/run.log: a run's log for people, beside run.h5 (which holds the same numbers for programs). Written
// when the run starts (what it is: resolved spec, id, revision, command, start) and rewritten, atomically,
// when it ends: the stage timings and the stability guard's verdict (passed, with its limits and the
// largest overlap sampled; or its diagnosis of what went unstable).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/cell_run.hpp"

namespace dem::app {

struct RunLog {
  std::filesystem::path path;
  std::string head;  // what the run is, fixed at its start

  // Writes the head: run id, code revision, command line, start time and source, the resolved spec.
  void start(const std::string& run_id, const std::string& revision, const std::string& command_line, const std::string& started_utc,
             const std::string& initial, const std::string& spec_source, const std::string& spec_text);
  // The head, then the stages, the guard's verdict and the end.
  void finish(const scene::CellRunResult& r, const std::string& finished_utc, const std::string& steady_line = "");
  void fail(const std::string& diagnosis, const std::string& finished_utc);
};

}  // namespace dem::app
