// Reading spec layers into the cell spec's values: a TOML table (the base file, a preset) or a
// "section.key=value" override, key by key, every value typed and range-checked where it was written.
// Internal to the spec library.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "spec/cell_keys.hpp"
#include "spec/toml_support.hpp"

namespace dem::spec::detail {

// What the layers read so far have set, and where.
struct Applied {
  // Where each key was last set ("file:line:col") and in which order, so a consistency error can point
  // at the most recent of the keys involved (an override, a preset, the base file).
  struct Set {
    std::string where;
    std::tuple<int, int, int> order;  // layer, line, column (toml++ tables iterate in key order, not file order)
  };
  std::map<std::string, Set> set_keys;
  int layer = 0;
  std::vector<std::pair<const KeyDef*, std::pair<double, const toml::node*>>> relative;  // x R_s values
  // length_list entries: (value, relative?, node), resolved once R_s is known.
  std::map<const KeyDef*, std::vector<std::tuple<double, bool, const toml::node*>>> lists;
};

// Applies every key of `root` (one layer: `file` names it in messages) to `c`; unknown sections and keys
// are errors with the nearest known name suggested. Lengths written as "<x>R_s" are queued in `applied`.
void apply_table(const toml::table& root, const std::string& file, Values& c, Applied& applied);
// "section.key=value" as a one-line TOML document, so values are typed exactly as in files.
toml::table override_table(const std::string& text);

}  // namespace dem::spec::detail
