#include "spec/hard_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "spec/cell_spec.hpp"
#include "spec/toml_support.hpp"

namespace dem::spec {

namespace {

using detail::fail;
using detail::where;

void check_keys(const toml::table& t, const std::string& file, const std::string& section,
                const std::vector<std::string>& known) {
  for (auto&& [key, node] : t) {
    const std::string k(key.str());
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw SpecError(where(key.source(), file) + ": unknown key '" + k + "' in " + section + detail::suggest(k, known));
  }
}

const toml::node& required(const toml::table& t, const toml::node& owner, const std::string& file, const char* key) {
  const toml::node* n = t[key].node();
  if (!n) fail(owner, file, std::string("[case] needs ") + key);
  return *n;
}

long positive_count(const toml::node& n, const std::string& file, const char* key) {
  if (!n.is_integer() || *n.value<std::int64_t>() <= 0) fail(n, file, std::string(key) + ": expected a whole number > 0");
  return static_cast<long>(*n.value<std::int64_t>());
}

std::string string_of(const toml::node& n, const std::string& file, const char* key) {
  if (!n.is_string()) fail(n, file, std::string(key) + ": expected a string");
  return *n.value<std::string>();
}

}  // namespace

hard::CaseSpec read_hard_case(const std::string& path, const std::vector<hard::Scenario>& scenarios) {
  const toml::table doc = detail::parse_document(detail::read_text_file(path), path);
  hard::CaseSpec spec;
  spec.source = path;
  spec.name = std::filesystem::path(path).stem().string();
  check_keys(doc, path, "a hard case (expected [case] and [params])", {"case", "params"});
  const toml::node* case_node = doc["case"].node();
  if (!case_node || !case_node->is_table()) throw SpecError(path + ":1:1: a hard case needs a [case] table");
  const toml::table& c = *case_node->as_table();
  check_keys(c, path, "[case]", {"title", "scenario", "expect", "steps", "long_steps"});
  spec.title = string_of(required(c, *case_node, path, "title"), path, "title");
  const toml::node& scenario_node = required(c, *case_node, path, "scenario");
  spec.scenario = string_of(scenario_node, path, "scenario");
  const auto found = std::find_if(scenarios.begin(), scenarios.end(),
                                  [&](const hard::Scenario& s) { return s.name == spec.scenario; });
  const hard::Scenario* scenario = found == scenarios.end() ? nullptr : &*found;
  if (!scenario) {
    std::vector<std::string> names;
    for (const auto& s : scenarios) names.push_back(s.name);
    fail(scenario_node, path, "unknown scenario '" + spec.scenario + "'" + detail::suggest(spec.scenario, names));
  }
  const toml::node& expect_node = required(c, *case_node, path, "expect");
  const std::string expect = string_of(expect_node, path, "expect");
  if (expect == "stable") spec.expect = hard::Expect::stable;
  else if (expect == "diagnosed") spec.expect = hard::Expect::diagnosed;
  else if (expect == "either") spec.expect = hard::Expect::either;
  else fail(expect_node, path, "expect: \"" + expect + "\" is none of \"stable\", \"diagnosed\", \"either\"");
  spec.steps = positive_count(required(c, *case_node, path, "steps"), path, "steps");
  const toml::node& long_node = required(c, *case_node, path, "long_steps");
  spec.long_steps = positive_count(long_node, path, "long_steps");
  if (spec.long_steps < spec.steps) fail(long_node, path, "long_steps: the long form cannot be shorter than steps");

  for (const hard::ParamDef& d : scenario->params) {
    if (d.is_text) spec.params.words[d.name] = d.text;
    else spec.params.numbers[d.name] = d.number;
  }
  if (const toml::node* p = doc["params"].node()) {
    const toml::table* t = p->as_table();
    if (!t) fail(*p, path, "[params] must be a table");
    std::vector<std::string> known;
    for (const hard::ParamDef& d : scenario->params) known.push_back(d.name);
    check_keys(*t, path, "[params] of scenario '" + spec.scenario + "'", known);
    for (auto&& [key, node] : *t) {
      const auto def = std::find_if(scenario->params.begin(), scenario->params.end(),
                                    [&](const hard::ParamDef& d) { return d.name == key.str(); });
      const std::string name(key.str());
      if (def->is_text) {
        const std::string w = string_of(node, path, name.c_str());
        if (!def->choices.empty() && std::find(def->choices.begin(), def->choices.end(), w) == def->choices.end())
          fail(node, path, name + ": \"" + w + "\" is not one of the scenario's choices" + detail::suggest(w, def->choices));
        spec.params.words[name] = w;
      } else {
        const std::optional<double> x = node.value<double>();
        if (!(node.is_integer() || node.is_floating_point()) || !x || !std::isfinite(*x))
          fail(node, path, name + ": expected a finite number");
        spec.params.numbers[name] = *x;
      }
    }
  }
  return spec;
}

}  // namespace dem::spec
