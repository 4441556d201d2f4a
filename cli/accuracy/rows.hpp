// The rows of the accuracy study as recorded: what each run cost and how it ended (run.h5,
// run.failed.txt, its pack's failure), and per row its status, cost and observables from its pooled
// ensembles. Nothing is timed here: a row's cost is what its runs recorded.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cli/accuracy/value.hpp"

namespace dem::app::accuracy {

// What one run cost and how it ended.
struct RunRecord {
  bool done = false;
  std::string failure;     // run.failed.txt, or its pack's failure ("" if none)
  double cpu_s = NAN, wall_s = NAN, particle_steps = NAN;
  bool estimated = false;  // resumed or without cpu_s: the cost from its particle-steps and measured rate
  std::string pack_id;
  double pack_cpu_s = NAN;
  bool shared = false;     // its run.h5 is hard-linked into another results tree (reused, not run here)
};

// One run of the plan, from results tree R.
RunRecord read_record(const nlohmann::json& run, const std::filesystem::path& R);
// Every run of the plan, by id.
std::map<std::string, RunRecord> read_records(const nlohmann::json& plan, const std::filesystem::path& R);
// The whole study: its distinct runs and packs as recorded, and the part other results trees share.
nlohmann::json study_totals(const std::map<std::string, RunRecord>& records);

// The observable `obs` of a plan row from its ensembles (the one at the observable's height, or H* over
// its sweep); no value where they are not pooled yet.
Value observable_of(const nlohmann::json& row, const nlohmann::json& obs, const std::filesystem::path& R,
                    const nlohmann::json& heights);

// One row of a knob: status, cost, the observables (in the plan's order).
struct Row {
  const nlohmann::json* knob;  // in the plan
  const nlohmann::json* spec;  // the plan's row
  std::string status, diagnosis;  // ok, unstable, failed or incomplete; the failure behind it
  double cpu_s = 0, wall_s = 0, pack_cpu_s = 0, particle_steps = 0;
  bool estimated = false, pack_cost_known = true;
  std::size_t runs = 0, done = 0;
  std::vector<Value> values;
  // The runs at the observables' own heights (0.4 and 0.9 R_s, say), without the rest of a sweep that
  // only H* needs: what a row's headline numbers cost, so that rows with and without a sweep compare.
  double headline_cpu_s = 0;
  // What observable q cost: the whole row for a sweep observable (H*), the headline runs otherwise.
  double cost_s(const nlohmann::json& obs) const { return obs.at("sweep").get<bool>() ? cpu_s : headline_cpu_s; }
};

// Every row of every knob, in the plan's order.
std::vector<Row> read_rows(const nlohmann::json& plan, const std::filesystem::path& R,
                           const std::map<std::string, RunRecord>& records);

// The first row of r's knob marked `key` in the plan ("reference", "sweep_reference"; a row without the
// key: its "reference"), or null.
const Row* row_marked(const std::vector<Row>& rows, const Row& r, const char* key);
// The row r's observable is judged against: the knob's reference, or for H* (a sweep observable) its
// sweep reference, the most careful row with a sweep (the same row unless the spec names another).
const Row* reference_of(const std::vector<Row>& rows, const Row& r, const nlohmann::json& obs);

}  // namespace dem::app::accuracy
