#include "spec/figure_spec.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "spec/cell_spec.hpp"
#include "spec/toml_support.hpp"

namespace dem::spec {

namespace {

using detail::fail;
using detail::where;

const std::vector<std::string> kSections = {"figure", "runs", "analysis", "plot", "paper"};

double length_or_fail(const toml::node& n, const std::string& file, const std::string& key, double rs) {
  const auto x = detail::read_length(n, rs);
  if (!x || !std::isfinite(*x) || *x <= 0.0) fail(n, file, key + ": expected a height > 0 (d, or a string like \"0.4R_s\")");
  return *x;
}

void check_keys(const toml::table& t, const std::string& file, const std::string& section, const std::vector<std::string>& known) {
  for (auto&& [key, node] : t) {
    const std::string k(key.str());
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw SpecError(where(key.source(), file) + ": unknown key '" + k + "' in [" + section + "]" + detail::suggest(k, known));
  }
}

// A checked setting's value as JSON (numbers shortest round-trip; strings escaped).
std::string as_json(const toml::node& n) {
  if (const auto* arr = n.as_array()) {
    std::string out = "[";
    for (const toml::node& e : *arr) out += (out.size() > 1 ? ", " : "") + as_json(e);
    return out + "]";
  }
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (n.is_string()) {
    std::string out = "\"";
    const std::string text = *n.value<std::string>();  // a copy: the optional is a temporary
    for (const unsigned char c : text) {
      if (c == '"' || c == '\\') out += '\\', out += static_cast<char>(c);
      else if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out += buf;
      } else out += static_cast<char>(c);
    }
    return out + "\"";
  }
  char buf[32];
  const double v = *n.value<double>();
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

const char* kind_name(SettingKind k) {
  switch (k) {
    case SettingKind::number: return "a number";
    case SettingKind::flag: return "true or false";
    case SettingKind::text: return "a string";
    case SettingKind::numbers: return "a list of numbers";
    case SettingKind::texts: return "a list of strings";
    case SettingKind::number_lists: return "a list of lists of numbers";
  }
  return "?";
}

bool is_hex_colour(const std::string& v) {
  if (v.size() != 7 || v[0] != '#') return false;
  return std::all_of(v.begin() + 1, v.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
}

std::string choice_list(const std::vector<std::string>& c) {
  std::string out;
  for (const auto& x : c) out += (out.empty() ? "" : ", ") + ("\"" + x + "\"");
  return out;
}

void check_number(const toml::node& n, const std::string& file, const std::string& what, const FigureSetting& s) {
  const auto v = n.value<double>();
  if (!(n.is_floating_point() || n.is_integer()) || !v || !std::isfinite(*v))
    fail(n, file, what + ": expected a finite number");
  if (*v < s.min || *v > s.max) {
    std::ostringstream os;
    os << what << ": " << *v << " is outside [" << s.min << ", " << s.max << "]";
    fail(n, file, os.str());
  }
}

void check_text(const toml::node& n, const std::string& file, const std::string& what, const FigureSetting& s) {
  if (!n.is_string()) fail(n, file, what + ": expected a string");
  const std::string v = *n.value<std::string>();
  if (s.choices.empty()) return;
  const bool hex_ok = std::find(s.choices.begin(), s.choices.end(), "#rrggbb") != s.choices.end();
  if (std::find(s.choices.begin(), s.choices.end(), v) == s.choices.end() && !(hex_ok && is_hex_colour(v)))
    fail(n, file, what + ": \"" + v + "\" is not one of " + choice_list(s.choices) + detail::suggest(v, s.choices));
}

void check_list_length(const toml::array& a, const toml::node& n, const std::string& file, const std::string& what,
                       std::size_t length) {
  if (a.empty()) fail(n, file, what + ": the list is empty");
  if (length != 0 && a.size() != length)
    fail(n, file, what + ": expected " + std::to_string(length) + " values, got " + std::to_string(a.size()));
}

void check_numbers(const toml::array& a, const toml::node& n, const std::string& file, const std::string& what,
                   const FigureSetting& s) {
  check_list_length(a, n, file, what, s.length);
  double last = -std::numeric_limits<double>::infinity();
  for (const toml::node& e : a) {
    check_number(e, file, what, s);
    const double v = *e.value<double>();
    if (s.ascending && !(v > last)) fail(e, file, what + ": the values must be strictly ascending");
    last = v;
  }
}

// Checks one setting's value against its declaration (located errors).
void check_setting(const toml::node& n, const std::string& file, const FigureSetting& s) {
  const std::string what = s.section + "." + s.key;
  switch (s.kind) {
    case SettingKind::number: check_number(n, file, what, s); return;
    case SettingKind::flag:
      if (!n.is_boolean()) fail(n, file, what + ": expected true or false");
      return;
    case SettingKind::text: check_text(n, file, what, s); return;
    case SettingKind::numbers:
      if (!n.is_array()) fail(n, file, what + ": expected " + std::string(kind_name(s.kind)));
      check_numbers(*n.as_array(), n, file, what, s);
      return;
    case SettingKind::texts: {
      if (!n.is_array()) fail(n, file, what + ": expected " + std::string(kind_name(s.kind)));
      check_list_length(*n.as_array(), n, file, what, s.length);
      for (const toml::node& e : *n.as_array()) check_text(e, file, what, s);
      return;
    }
    case SettingKind::number_lists: {
      if (!n.is_array()) fail(n, file, what + ": expected " + std::string(kind_name(s.kind)));
      check_list_length(*n.as_array(), n, file, what, s.length);
      FigureSetting inner = s;
      inner.length = 0;
      for (const toml::node& e : *n.as_array()) {
        if (!e.is_array()) fail(e, file, what + ": expected a list of numbers in each place");
        check_numbers(*e.as_array(), e, file, what, inner);
      }
      return;
    }
  }
}

// A section's settings as a JSON object: each declared key, the spec's value or the default.
std::string resolve_section(const toml::table* t, const std::string& file, const std::string& section,
                            const std::vector<FigureSetting>* declared, const std::string& figure) {
  std::vector<std::string> known;
  if (declared)
    for (const auto& s : *declared)
      if (s.section == section) known.push_back(s.key);
  if (t)
    for (auto&& [key, node] : *t) {
      const std::string k(key.str());
      if (std::find(known.begin(), known.end(), k) == known.end())
        throw SpecError(where(key.source(), file) + ": unknown key '" + k + "' in [" + section + "]" +
                        (known.empty() ? " (" + figure + " reads no [" + section + "] settings)" : detail::suggest(k, known)));
    }
  std::string out = "{";
  if (declared)
    for (const auto& s : *declared) {
      if (s.section != section) continue;
      std::string value = s.default_json;
      if (t)
        if (const toml::node* n = (*t)[s.key].node()) {
          check_setting(*n, file, s);
          value = as_json(*n);
        }
      out += (out.size() > 1 ? ", " : "") + ("\"" + s.key + "\": ") + value;
    }
  return out + "}";
}

}  // namespace

FigureSpec parse_figure_spec(const std::string& text, const std::string& name, double rs, const FigureSettingTable& settings) {
  const toml::table root = detail::parse_document(text, name);
  FigureSpec f;
  f.source = name;
  f.name = std::filesystem::path(name).stem().string();
  for (auto&& [key, node] : root) {
    const std::string sec(key.str());
    if (std::find(kSections.begin(), kSections.end(), sec) == kSections.end())
      throw SpecError(where(key.source(), name) + ": unknown section [" + sec + "]" + detail::suggest(sec, kSections));
    if (!node.is_table()) fail(node, name, "'" + sec + "' must be a table ([" + sec + "])");
  }
  const toml::table* figure = root["figure"].as_table();
  if (!figure || !(*figure)["title"].is_string()) throw SpecError(name + ":1:1: a figure spec needs [figure] title = \"...\"");
  check_keys(*figure, name, "figure", {"title"});
  f.title = *(*figure)["title"].value<std::string>();

  const toml::table* runs = root["runs"].as_table();
  if (!runs || !(*runs)["fill_heights"]) throw SpecError(name + ":1:1: a figure spec needs [runs] fill_heights = \"sweep\" or a list of H");
  check_keys(*runs, name, "runs", {"fill_heights", "min_height", "max_height"});
  const toml::node& heights = *(*runs)["fill_heights"].node();
  if (heights.is_string()) {
    if (*heights.value<std::string>() != "sweep")
      fail(heights, name, "runs.fill_heights: expected \"sweep\" or a list of heights like [\"0.4R_s\", \"0.88R_s\"]");
    f.whole_sweep = true;
  } else if (const toml::array* list = heights.as_array(); list && !list->empty()) {
    f.whole_sweep = false;
    for (const toml::node& h : *list) f.heights.push_back(length_or_fail(h, name, "runs.fill_heights", rs));
  } else {
    fail(heights, name, "runs.fill_heights: expected \"sweep\" or a non-empty list of heights");
  }
  for (const char* bound : {"min_height", "max_height"})
    if (const toml::node* n = (*runs)[bound].node()) {
      if (!f.whole_sweep) fail(*n, name, std::string("runs.") + bound + " filters the sweep: use it with fill_heights = \"sweep\"");
      (std::string(bound) == "min_height" ? f.min_height : f.max_height) = length_or_fail(*n, name, std::string("runs.") + bound, rs);
    }
  if (f.min_height > f.max_height) throw SpecError(name + ":1:1: runs.min_height exceeds runs.max_height");
  const std::vector<FigureSetting>* declared = nullptr;
  for (const auto& [figure, keys] : settings)
    if (figure == f.name) declared = &keys;
  f.analysis_json = resolve_section(root["analysis"].as_table(), name, "analysis", declared, f.name);
  f.plot_json = resolve_section(root["plot"].as_table(), name, "plot", declared, f.name);
  f.paper_json = resolve_section(root["paper"].as_table(), name, "paper", declared, f.name);
  return f;
}

FigureSpec load_figure_spec(const std::string& path, double split_radius, const FigureSettingTable& settings) {
  return parse_figure_spec(detail::read_text_file(path), path, split_radius, settings);
}

std::string describe_figure_settings(const FigureSettingTable& settings) {
  std::string out;
  for (const auto& [figure, keys] : settings)
    for (const auto& s : keys) out += figure + " " + s.section + "." + s.key + " = " + s.default_json + "  # " + s.doc + "\n";
  return out;
}

FigurePick pick_runs(const FigureSpec& f, const std::vector<double>& sweep) {
  FigurePick pick;
  if (sweep.empty()) return pick;
  if (f.whole_sweep) {
    for (std::size_t i = 0; i < sweep.size(); ++i)
      if (sweep[i] >= f.min_height && sweep[i] <= f.max_height) pick.runs.push_back(i);
  } else {
    for (const double h : f.heights) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < sweep.size(); ++i) {
        const double di = std::fabs(sweep[i] - h), db = std::fabs(sweep[best] - h);
        if (di < db || (di == db && sweep[i] < sweep[best])) best = i;
      }
      pick.requested.push_back({h, best});
      if (std::find(pick.runs.begin(), pick.runs.end(), best) == pick.runs.end()) pick.runs.push_back(best);
    }
  }
  std::sort(pick.runs.begin(), pick.runs.end(), [&](std::size_t a, std::size_t b) { return sweep[a] < sweep[b]; });
  return pick;
}

}  // namespace dem::spec
