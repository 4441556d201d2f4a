#include "spec/accuracy_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>

#include "spec/cell_spec.hpp"
#include "spec/toml_support.hpp"

namespace dem::spec {

namespace {

using detail::fail;
using detail::where;

void check_keys(const toml::table& t, const std::string& file, const std::string& section, const std::vector<std::string>& known) {
  for (auto&& [key, node] : t) {
    const std::string k(key.str());
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw SpecError(where(key.source(), file) + ": unknown key '" + k + "' in " + section + detail::suggest(k, known));
  }
}

// Finite and > 0 (TOML has nan and inf).
bool positive(double x) { return std::isfinite(x) && x > 0.0; }

// A number node's value; nullopt for any other node, and for an integer no double holds exactly (such
// as 9223372036854775807: toml++ then gives no value, which was dereferenced all the same).
std::optional<double> number(const toml::node& n) {
  if (!(n.is_floating_point() || n.is_integer())) return std::nullopt;
  return n.value<double>();
}

std::string text_of(const toml::node& n, const std::string& file, const std::string& key) {
  if (!n.is_string()) fail(n, file, key + ": expected a string");
  return *n.value<std::string>();
}

// A scalar as the value text of a --set override (exact: it reads back as the same double), and as a
// row label (the same text, with "5e-04" written 5e-4).
std::string scalar_text(const toml::node& n, const std::string& file, const std::string& key) {
  if (n.is_string()) return *n.value<std::string>();
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (n.is_integer()) return std::to_string(*n.value<std::int64_t>());
  if (n.is_floating_point()) {
    char buf[64];
    std::string s(buf, std::to_chars(buf, buf + sizeof buf, *n.value<double>()).ptr);
    for (const char* pad : {"e-0", "e+0"})
      if (const auto p = s.find(pad); p != std::string::npos) s.erase(p + 2, 1);
    if (const auto p = s.find("e+"); p != std::string::npos) s.erase(p + 1, 1);
    return s;
  }
  fail(n, file, key + ": expected a number, a string or true/false");
}

std::string override_value(const toml::node& n, const std::string& text) {
  return n.is_string() ? "\"" + text + "\"" : text;
}

// The rows of one knob; `key` is what a plain value sets.
std::vector<AccuracyRowSpec> read_rows(const toml::array& values, const std::string& file, const std::string& knob,
                                       const std::string& key) {
  std::vector<AccuracyRowSpec> rows;
  std::set<std::string> labels;
  for (const toml::node& v : values) {
    AccuracyRowSpec row;
    row.where = where(v.source(), file);
    if (const toml::table* t = v.as_table()) {
      check_keys(*t, file, "a value of knob '" + knob + "'", {"value", "label", "set", "preset"});
      if (const toml::node* x = (*t)["value"].node()) {
        if (key.empty()) fail(*x, file, "knob '" + knob + "' has no key: a value table gives its overrides in set = [...]");
        const std::string s = scalar_text(*x, file, "value");
        row.overrides.push_back(key + "=" + override_value(*x, s));
        row.label = s;
      }
      if (const toml::node* l = (*t)["label"].node()) row.label = text_of(*l, file, "label");
      if (const toml::node* s = (*t)["set"].node()) {
        const toml::array* list = s->as_array();
        if (!list) fail(*s, file, "set: expected a list of \"section.key=value\" strings");
        for (const toml::node& o : *list) {
          const std::string text = text_of(o, file, "set");
          if (text.find('=') == std::string::npos) fail(o, file, "set: '" + text + "' is not section.key=value");
          row.overrides.push_back(text);
        }
      }
      if (const toml::node* p = (*t)["preset"].node()) row.preset = text_of(*p, file, "preset");
      if (row.label.empty()) fail(v, file, "a value table of knob '" + knob + "' needs a label (or a value)");
    } else {
      if (key.empty()) fail(v, file, "knob '" + knob + "' has no key: give its values as tables { label = ..., set = [...] }");
      row.label = scalar_text(v, file, "values");
      row.overrides.push_back(key + "=" + override_value(v, row.label));
    }
    if (!labels.insert(row.label).second) fail(v, file, "knob '" + knob + "' lists '" + row.label + "' twice");
    rows.push_back(std::move(row));
  }
  return rows;
}

// The row of `knob` a node names (a plain value or a label); fails if none.
AccuracyRowSpec& row_named(std::vector<AccuracyRowSpec>& rows, const toml::node& n, const std::string& file, const std::string& knob) {
  const std::string s = scalar_text(n, file, "knob '" + knob + "'");
  for (auto& r : rows) {
    if (r.label == s) return r;
    // 2e5 and 200000.0 name the same value
    if (const auto value = number(n)) {
      double x = 0.0;
      const auto res = std::from_chars(r.label.data(), r.label.data() + r.label.size(), x);
      if (res.ec == std::errc() && res.ptr == r.label.data() + r.label.size() && x == *value) return r;
    }
  }
  fail(n, file, "knob '" + knob + "' has no value or label '" + s + "'");
}

}  // namespace

AccuracySpec parse_accuracy_spec(const std::string& text, const std::string& name) {
  const toml::table root = detail::parse_document(text, name);
  check_keys(root, name, "the accuracy spec (sections [accuracy], [[observable]], [[knob]])", {"accuracy", "observable", "knob"});
  AccuracySpec s;
  s.source = name;
  const toml::table* a = root["accuracy"].as_table();
  if (!a) throw SpecError(name + ":1:1: an accuracy spec needs [accuracy] with title and base");
  check_keys(*a, name, "[accuracy]", {"title", "base", "realisations", "presets", "tolerance"});
  if (!(*a)["title"] || !(*a)["base"]) throw SpecError(name + ":1:1: [accuracy] needs title and base (a preset name)");
  s.title = text_of(*(*a)["title"].node(), name, "accuracy.title");
  s.base = text_of(*(*a)["base"].node(), name, "accuracy.base");
  if (const toml::node* n = (*a)["realisations"].node()) {
    if (!n->is_integer() || *n->value<std::int64_t>() < 1 || *n->value<std::int64_t>() > 1000)
      fail(*n, name, "accuracy.realisations: expected an integer in [1, 1000]");
    s.realisations = static_cast<int>(*n->value<std::int64_t>());
  }
  if (const toml::node* n = (*a)["presets"].node()) {
    const toml::array* list = n->as_array();
    if (!list) fail(*n, name, "accuracy.presets: expected a list of preset names");
    for (const toml::node& p : *list) s.presets.push_back(text_of(p, name, "accuracy.presets"));
  }

  if (const toml::node* n = (*a)["tolerance"].node()) {
    const toml::table* t = n->as_table();
    if (!t) fail(*n, name, "accuracy.tolerance: expected a table { observable = tolerance, ... }");
    for (auto&& [key, v] : *t) {
      const auto x = number(v);
      if (!x || !positive(*x)) fail(v, name, "accuracy.tolerance." + std::string(key.str()) + ": expected a finite number > 0");
      s.tolerance.emplace_back(std::string(key.str()), *x);
    }
  }
  const toml::array* observables = root["observable"].as_array();
  if (!observables || observables->empty()) throw SpecError(name + ":1:1: an accuracy spec needs [[observable]] entries");
  for (const toml::node& o : *observables) {
    const toml::table* t = o.as_table();
    if (!t) fail(o, name, "[[observable]] must be a table");
    check_keys(*t, name, "[[observable]]", {"name", "H", "paper", "paper_error"});
    AccuracyObservable ob;
    ob.where = where(o.source(), name);
    if (!(*t)["name"]) fail(o, name, "[[observable]] needs a name");
    ob.name = text_of(*(*t)["name"].node(), name, "observable.name");
    ob.sweep = ob.name == "H_star_over_Rs";
    if (const toml::node* h = (*t)["H"].node()) {
      if (ob.sweep) fail(*h, name, "H_star_over_Rs comes from a row's whole sweep: it takes no H");
      if (!h->is_string()) fail(*h, name, "observable.H: expected a height relative to each row's R_s, like \"0.4R_s\"");
      ob.h_text = text_of(*h, name, "observable.H");
      const auto x = detail::relative_to_split_radius(ob.h_text);
      if (!x || !positive(*x)) fail(*h, name, "observable.H: expected a height relative to each row's R_s, like \"0.4R_s\"");
      ob.h_over_rs = *x;
    } else if (!ob.sweep) {
      fail(o, name, "observable '" + ob.name + "' needs H (\"0.4R_s\")");
    }
    for (const char* k : {"paper", "paper_error"})
      if (const toml::node* p = (*t)[k].node()) {
        const auto x = number(*p);
        if (!x || !std::isfinite(*x)) fail(*p, name, std::string("observable.") + k + ": expected a finite number");
        (std::string(k) == "paper" ? ob.paper : ob.paper_error) = *x;
        if (std::string(k) == "paper") ob.has_paper = true;
        else if (!(ob.paper_error >= 0.0)) fail(*p, name, "observable.paper_error: expected a number >= 0");
      }
    if ((*t)["paper_error"] && !ob.has_paper) fail(*(*t)["paper_error"].node(), name, "observable.paper_error without paper");
    s.observables.push_back(ob);
  }

  for (const auto& [obs, tol] : s.tolerance) {
    bool known = false;
    for (const auto& o : s.observables) known |= o.name == obs;
    if (!known) throw SpecError(name + ":1:1: accuracy.tolerance names '" + obs + "', which is no [[observable]] of this spec");
  }
  const toml::array* knobs = root["knob"].as_array();
  if (!knobs || knobs->empty()) throw SpecError(name + ":1:1: an accuracy spec needs [[knob]] entries");
  std::set<std::string> names;
  for (const toml::node& k : *knobs) {
    const toml::table* t = k.as_table();
    if (!t) fail(k, name, "[[knob]] must be a table");
    check_keys(*t, name, "[[knob]]", {"name", "title", "key", "values", "reference", "sweep", "sweep_reference", "extrapolate_to", "claim",
                                              "claim_tolerance"});
    AccuracyKnob knob;
    if (!(*t)["name"] || !(*t)["title"] || !(*t)["values"] || !(*t)["reference"])
      fail(k, name, "[[knob]] needs name, title, values and reference");
    knob.name = text_of(*(*t)["name"].node(), name, "knob.name");
    if (knob.name.empty() || knob.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      fail(*(*t)["name"].node(), name, "knob.name: lower-case letters, digits and _ only (it names files)");
    if (!names.insert(knob.name).second) fail(*(*t)["name"].node(), name, "knob '" + knob.name + "' is defined twice");
    knob.title = text_of(*(*t)["title"].node(), name, "knob.title");
    const std::string key = (*t)["key"] ? text_of(*(*t)["key"].node(), name, "knob.key") : "";
    const toml::array* values = (*t)["values"].as_array();
    if (!values || values->empty()) fail(*(*t)["values"].node(), name, "knob.values: expected a non-empty list");
    knob.rows = read_rows(*values, name, knob.name, key);
    row_named(knob.rows, *(*t)["reference"].node(), name, knob.name).reference = true;
    if (const toml::node* sw = (*t)["sweep"].node()) {
      const toml::array* list = sw->as_array();
      if (!list) fail(*sw, name, "knob.sweep: expected a list of the values (or labels) whose rows run the whole sweep");
      for (const toml::node& v : *list) row_named(knob.rows, v, name, knob.name).sweep = true;
    }
    // H* needs a sweep: where the most careful row has none (8 realisations of every height are not
    // affordable), the knob names the most careful row that has one.
    if (const toml::node* sr = (*t)["sweep_reference"].node()) {
      AccuracyRowSpec& row = row_named(knob.rows, *sr, name, knob.name);
      if (!row.sweep) fail(*sr, name, "knob.sweep_reference: '" + row.label + "' is not one of the knob's sweep rows");
      row.sweep_reference = true;
    } else {
      for (auto& row : knob.rows) row.sweep_reference = row.reference;
    }
    if (const toml::node* e = (*t)["extrapolate_to"].node()) {
      const auto x = number(*e);
      if (!x || !positive(*x)) fail(*e, name, "knob.extrapolate_to: expected the R_s (d) to extrapolate to, finite and > 0");
      knob.extrapolate_to = *x;
    }
    if (const toml::node* c = (*t)["claim"].node()) knob.claim = text_of(*c, name, "knob.claim");
    if (const toml::node* c = (*t)["claim_tolerance"].node()) {
      if (knob.claim.empty()) fail(*c, name, "knob.claim_tolerance without a claim");
      const auto x = number(*c);
      if (!x || !positive(*x)) fail(*c, name, "knob.claim_tolerance: expected a finite fraction > 0");
      knob.claim_tolerance = *x;
    } else if (!knob.claim.empty()) {
      fail(*(*t)["claim"].node(), name, "knob.claim needs claim_tolerance (the relative change it allows)");
    }
    s.knobs.push_back(std::move(knob));
  }
  return s;
}

AccuracySpec load_accuracy_spec(const std::string& path) {
  return parse_accuracy_spec(detail::read_text_file(path), path);
}

}  // namespace dem::spec
