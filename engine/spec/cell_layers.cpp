#include "spec/cell_layers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "spec/cell_spec.hpp"

namespace dem::spec::detail {

namespace {

// Reads a number, or for length keys a string "<x>R_s"; returns the value and whether it is relative.
std::pair<double, bool> read_number(const KeyDef& k, const toml::node& n, const std::string& file) {
  if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) return {*v, false};
  if ((k.kind == Kind::length || k.kind == Kind::length_list) && n.is_string()) {
    const std::string s = *n.value<std::string>();
    if (const auto x = relative_to_split_radius(s)) return {*x, true};
    fail(n, file, std::string(k.section) + "." + k.name + ": expected a number of d or a string like \"0.4R_s\", got \"" + s + "\"");
  }
  fail(n, file, std::string(k.section) + "." + k.name + ": expected a number (" + k.unit + ")");
}

// A path relative to the spec file naming it (to the working directory for --set overrides).
std::string resolve_path(const std::string& value, const toml::node& n) {
  const std::filesystem::path p(value);
  const std::string origin = n.source().path ? *n.source().path : "";
  if (p.is_absolute() || origin.empty() || origin.rfind("--set", 0) == 0) return p.lexically_normal().string();
  return (std::filesystem::path(origin).parent_path() / p).lexically_normal().string();
}

void apply_key(const KeyDef& k, const toml::node& n, const std::string& file, Values& c, Applied& applied) {
  const std::string full = std::string(k.section) + "." + k.name;
  switch (k.kind) {
    case Kind::real:
    case Kind::length: {
      const auto [x, relative] = read_number(k, n, file);
      if (!std::isfinite(x)) fail(n, file, full + ": must be finite");
      // A later value (an override) replaces an earlier relative one instead of being resolved over.
      std::erase_if(applied.relative, [&](const auto& r) { return r.first == &k; });
      if (relative) {
        applied.relative.push_back({&k, {x, &n}});
      } else {
        if (x < k.lo || (k.lo_open && x == k.lo) || x > k.hi)
          fail(n, file, full + ": must be " + range_text(k) + " (" + k.unit + "), got " + std::to_string(x));
        k.real(c) = x;
      }
      break;
    }
    case Kind::integer: {
      auto v = n.value<std::int64_t>();
      if (!n.is_integer() || !v) fail(n, file, full + ": expected an integer");
      if (*v < k.lo || *v > k.hi) fail(n, file, full + ": must be " + range_text(k) + ", got " + std::to_string(*v));
      k.integer(c) = static_cast<int>(*v);
      break;
    }
    case Kind::boolean: {
      if (!n.is_boolean()) fail(n, file, full + ": expected true or false");
      k.boolean(c) = *n.value<bool>();
      break;
    }
    case Kind::text: {
      if (!n.is_string()) fail(n, file, full + ": expected a string");
      const std::string s = *n.value<std::string>();
      if (!k.choices.empty() && std::find(k.choices.begin(), k.choices.end(), s) == k.choices.end()) {
        std::string list;
        for (const auto& ch : k.choices) list += (list.empty() ? "" : ", ") + ("\"" + ch + "\"");
        fail(n, file, full + ": must be one of " + list + ", got \"" + s + "\"");
      }
      k.text(c) = s;
      break;
    }
    case Kind::path: {
      if (!n.is_string()) fail(n, file, full + ": expected a file path (a string)");
      k.text(c) = n.value<std::string>()->empty() ? "" : resolve_path(*n.value<std::string>(), n);
      break;
    }
    case Kind::seed: {
      auto v = n.value<std::int64_t>();
      if (!n.is_integer() || !v || *v < 0) fail(n, file, full + ": expected a non-negative integer");
      c.cell.seed = static_cast<std::uint64_t>(*v);
      break;
    }
    case Kind::type_map: {
      const toml::table* tbl = n.as_table();
      if (!tbl) fail(n, file, full + ": expected a table of atom type -> family, e.g. { 1 = \"mobile\", 2 = \"frozen\" }");
      std::map<int, std::string> map;
      for (auto&& [key, value] : *tbl) {
        const std::string type(key.str());
        int t = 0;
        const auto [end, ec] = std::from_chars(type.data(), type.data() + type.size(), t);
        if (ec != std::errc() || end != type.data() + type.size() || t < 1)
          throw SpecError(where(key.source(), file) + ": " + full + ": atom types are positive integers, got '" + type + "'");
        const auto fam = value.value<std::string>();
        if (!value.is_string() || std::find(k.choices.begin(), k.choices.end(), *fam) == k.choices.end())
          fail(value, file, full + "." + type + ": must be one of \"mobile\", \"frozen\", \"frozen_rotating\", \"frozen_static\"");
        map[t] = *fam;
      }
      k.types(c) = std::move(map);
      break;
    }
    case Kind::length_list: {
      const toml::array* arr = n.as_array();
      if (!arr) fail(n, file, full + ": expected a list of heights, e.g. [\"0.2R_s\", \"0.4R_s\"]");
      auto& entries = applied.lists[&k];
      entries.clear();
      for (const toml::node& e : *arr) {
        const auto [x, relative] = read_number(k, e, file);
        if (!std::isfinite(x) || x <= 0.0) fail(e, file, full + ": every height must be > 0");
        entries.emplace_back(x, relative, &e);
      }
      break;
    }
  }
  applied.set_keys[full] = {where(n.source(), file),
                            {applied.layer, static_cast<int>(n.source().begin.line), static_cast<int>(n.source().begin.column)}};
}

}  // namespace

void apply_table(const toml::table& root, const std::string& file, Values& c, Applied& applied) {
  ++applied.layer;
  std::vector<std::string> sections;
  for (const auto& k : keys())
    if (std::find(sections.begin(), sections.end(), k.section) == sections.end()) sections.push_back(k.section);
  for (auto&& [sec_key, sec_node] : root) {
    const std::string sec(sec_key.str());
    if (std::find(sections.begin(), sections.end(), sec) == sections.end())
      throw SpecError(where(sec_key.source(), file) + ": unknown section [" + sec + "]" + suggest(sec, sections));
    const toml::table* tbl = sec_node.as_table();
    if (!tbl) fail(sec_node, file, "'" + sec + "' must be a table ([" + sec + "])");
    std::vector<std::string> names;
    for (const auto& k : keys())
      if (sec == k.section) names.push_back(k.name);
    for (auto&& [key, node] : *tbl) {
      const std::string name(key.str());
      const KeyDef* def = nullptr;
      for (const auto& k : keys())
        if (sec == k.section && name == k.name) def = &k;
      if (!def)
        throw SpecError(where(key.source(), file) + ": unknown key '" + name + "' in [" + sec + "]" + suggest(name, names));
      apply_key(*def, node, file, c, applied);
    }
  }
}

toml::table override_table(const std::string& text) {
  // One key on one line: a control character is refused (a NUL would also cut every message quoting the
  // override short, its location with it; a line break would let one --set set other keys).
  auto control = [](unsigned char c) { return (c < 0x20 && c != '\t') || c == 0x7f; };
  for (std::size_t i = 0; i < text.size(); ++i)
    if (control(static_cast<unsigned char>(text[i]))) {
      std::string shown;  // the override with its control characters as \xNN
      for (const char c : text) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(c));
        shown += control(static_cast<unsigned char>(c)) ? std::string(hex) : std::string(1, c);
      }
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", static_cast<unsigned char>(text[i]));
      throw SpecError("--set '" + shown + "':1:" + std::to_string(i + 1) + ": control character " + byte +
                      " in the override: write section.key=value on one line");
    }
  const auto eq = text.find('=');
  const std::string label = "--set '" + text + "'";
  if (eq == std::string::npos || eq == 0)
    throw SpecError(label + ":1:1: expected section.key=value");
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  const auto dot = path.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == path.size())
    throw SpecError(label + ":1:1: the key must be written section.key (e.g. geometry.fill_height)");
  // A dotted key on one line, so positions in the document are positions in the override.
  const std::string doc = path + "=";
  try {
    return toml::parse(doc + value + "\n", label);
  } catch (const toml::parse_error&) {
    // A bare word is taken as a string (e.g. contact.normal_law=hooke, geometry.fill_height=0.5R_s).
    try {
      return toml::parse(doc + "\"" + value + "\"\n", label);
    } catch (const toml::parse_error& e) {
      throw SpecError(label + ":1:" + std::to_string(eq + 2) + ": " + std::string(e.description()));
    }
  }
}

}  // namespace dem::spec::detail
