// The figure numbers of a run, where they sit in its analysis.json (apps/analyze_command.cpp) and their
// scale: pooled per fill height (apps/pool_command.cpp) and measured during a run averaging to a target.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "io/run_file_data.hpp"

namespace dem::app {

struct FigureNumber {
  const char* name;   // the pooled name, e.g. "R_c_over_Rs"
  const char* fit;    // the analysis.json object holding it ("" for the top level)
  const char* key;
  const char* error;  // its within-run error in the same object ("" if none)
  const char* fixed;  // its fixed-block error in fixed_block_errors ("" if none)
  bool per_rs;        // the value (and errors) divided by R_s
};

const std::vector<FigureNumber>& figure_numbers();
const FigureNumber* figure_number(const std::string& name);  // nullptr if unknown

// analysis.json's number `key` (in the object `fit`, "" for the top level); NaN if absent or the fit is
// flagged not ok.
double analysed(const nlohmann::json& analysis, const std::string& fit, const std::string& key);

// The analysis of a run (analysis.json's content) from its run file's data (apps/analyze_command.cpp).
nlohmann::json analyse_run_file(const std::string& run_file);
// The same from a run file already read (`file` names it in the result).
nlohmann::json analyse_run_data(const io::RunFileData& d, const std::string& file);

}  // namespace dem::app
