// The cell spec's keys: every key a cell spec may set, where its value lives, its unit, its range and
// which identities (run, pack) it enters; and the resolved spec written back as TOML. Internal to the
// spec library: cell_layers.cpp reads keys with it, cell_identity.cpp names runs and packs with it.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scene/cell_config.hpp"
#include "scene/initial_state.hpp"

namespace dem::spec::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Everything a spec sets: the cell, where its grains come from, and the sweep over fill heights.
struct Values {
  scene::CellConfig cell;
  scene::InitialSpec initial;
  std::string initial_source = "settle";
  std::vector<double> sweep_heights = {};
  int realisations = 1;
  bool check_dt = true;  // integration.check_dt: refuse a dt too large for the contact time
  std::string target_error;  // protocol.target_error as written ("R_c=0.005"); parsed into the cell
};

// The observables protocol.target_error can name (the figure numbers of a run's analysis), with the
// short names accepted for them: {full name, short name}.
extern const std::vector<std::pair<std::string, std::string>> kTargetNames;

enum class Kind { real, length, integer, boolean, text, seed, path, type_map, length_list };

// What a key can change: the result of a run (its id), and the shared settled pack (the pack id).
struct Affects {
  bool result = true;
  bool pack = true;
};


// One spec key: where it lives in Values, its unit, its allowed range.
struct KeyDef {
  const char* section;
  const char* name;
  Kind kind;
  const char* unit;
  const char* help;
  std::function<double&(Values&)> real;      // real, length
  std::function<int&(Values&)> integer;      // integer
  std::function<bool&(Values&)> boolean;     // boolean
  std::function<std::string&(Values&)> text; // text, path
  double lo = -kInf, hi = kInf;              // allowed range
  bool lo_open = false;                      // lo itself excluded
  std::vector<std::string> choices = {};     // for text
  Affects affects = {};
  std::function<std::vector<double>&(Values&)> list = {};           // length_list
  std::function<std::map<int, std::string>&(Values&)> types = {};  // type_map
  // A key added after runs were recorded: at its default it stays out of the ids, so that the runs and
  // packs of the same physics recorded before it existed keep their ids (the default is the old physics).
  const char* id_default = nullptr;
};

// Every key, in the order the resolved spec lists them.
const std::vector<KeyDef>& keys();
// "in [lo, hi]", "> lo", ... for messages.
std::string range_text(const KeyDef& k);
// The shortest text that reads back as the same double (so 29.2, not 29.199999999999999).
std::string format_real(double x);
// A TOML basic string.
std::string quoted(const std::string& s);
// A key's value in `v` as TOML.
std::string format_value(const KeyDef& k, const Values& v);
// The spec as TOML: every key, or only those with `want` (the identity of a run or of the pack).
std::string resolved_text(const Values& v, bool (*want)(const KeyDef&) = nullptr);

}  // namespace dem::spec::detail
