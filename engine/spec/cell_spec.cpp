#include "spec/cell_spec.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <fstream>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "sim/stability_guard.hpp"

namespace dem::spec {

namespace {

using scene::CellConfig;
constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Kind { real, length, integer, boolean, text, seed };

// One spec key: where it lives in CellConfig, its unit, its allowed range.
struct KeyDef {
  const char* section;
  const char* name;
  Kind kind;
  const char* unit;
  const char* help;
  std::function<double&(CellConfig&)> real;     // real, length
  std::function<int&(CellConfig&)> integer;     // integer
  std::function<bool&(CellConfig&)> boolean;    // boolean
  std::function<std::string&(CellConfig&)> text;// text
  double lo = -kInf, hi = kInf;                 // allowed range
  bool lo_open = false;                         // lo itself excluded
  std::vector<std::string> choices = {};        // for text
  bool affects_result = true;                   // part of the run id
};

KeyDef real(const char* s, const char* n, const char* unit, const char* help, std::function<double&(CellConfig&)> f,
            double lo, double hi, bool lo_open, Kind kind = Kind::real) {
  KeyDef k{s, n, kind, unit, help, std::move(f), {}, {}, {}};
  k.lo = lo;
  k.hi = hi;
  k.lo_open = lo_open;
  return k;
}

const std::vector<KeyDef>& keys() {
  static const std::vector<KeyDef> table = [] {
    std::vector<KeyDef> t;
    auto R = [&](const char* s, const char* n, const char* u, const char* h, auto f, double lo, double hi, bool open,
                 Kind kind = Kind::real) { t.push_back(real(s, n, u, h, f, lo, hi, open, kind)); };
    R("geometry", "split_radius", "d", "R_s, radius of the rotating inner disk",
      [](CellConfig& c) -> double& { return c.split_radius; }, 1.0, kInf, false);
    R("geometry", "outer_radius", "d or \"xR_s\"", "R_out, radius of the cylinder wall (paper: 1.3018R_s)",
      [](CellConfig& c) -> double& { return c.outer_radius; }, 0.0, kInf, true, Kind::length);
    R("geometry", "fill_height", "d or \"xR_s\"", "H, fill height: grains with centres above are trimmed",
      [](CellConfig& c) -> double& { return c.fill_height; }, 0.0, kInf, true, Kind::length);
    R("geometry", "bottom_diameter", "d", "diameter of the frozen bottom grains",
      [](CellConfig& c) -> double& { return c.bottom_diameter; }, 0.5, 2.0, false);
    t.push_back({"geometry", "floor", Kind::boolean, "-", "flat frictional floor under the bottom layer", {}, {},
                 [](CellConfig& c) -> bool& { return c.floor; }, {}});
    R("grains", "diameter", "d", "mean grain diameter", [](CellConfig& c) -> double& { return c.diameter; }, 0.5, 2.0,
      false);
    R("grains", "polydispersity", "-", "diameters uniform in [d(1-p), d(1+p)]",
      [](CellConfig& c) -> double& { return c.polydispersity; }, 0.0, 0.5, false);
    {
      KeyDef k{"contact", "normal_law", Kind::text, "-", "\"hertz\" (Silbert et al. 2001) or \"hooke\"", {}, {}, {},
               [](CellConfig& c) -> std::string& { return c.contact.normal_law; }};
      k.choices = {"hertz", "hooke"};
      t.push_back(k);
    }
    R("contact", "k_n", "m g / d", "normal stiffness", [](CellConfig& c) -> double& { return c.contact.k_n; }, 0.0, kInf,
      true);
    R("contact", "k_t", "m g / d", "tangential stiffness (default 2/7 k_n)",
      [](CellConfig& c) -> double& { return c.contact.k_t; }, 0.0, kInf, false);
    R("contact", "gamma_n", "sqrt(g/d)", "normal damping (0: none)",
      [](CellConfig& c) -> double& { return c.contact.gamma_n; }, 0.0, kInf, false);
    R("contact", "gamma_t", "sqrt(g/d)", "tangential damping (0: none)",
      [](CellConfig& c) -> double& { return c.contact.gamma_t; }, 0.0, kInf, false);
    R("contact", "mu", "-", "grain-grain friction coefficient (0: frictionless)",
      [](CellConfig& c) -> double& { return c.contact.mu; }, 0.0, 10.0, false);
    R("contact", "mu_wall", "-", "grain-wall friction coefficient",
      [](CellConfig& c) -> double& { return c.contact.mu_wall; }, 0.0, 10.0, false);
    R("drive", "omega", "sqrt(g/d)", "angular velocity of the inner disk (paper: 0.014)",
      [](CellConfig& c) -> double& { return c.omega; }, -kInf, kInf, false);
    R("drive", "gravity", "g", "gravitational acceleration along -z",
      [](CellConfig& c) -> double& { return c.gravity; }, 0.0, kInf, false);
    R("integration", "dt", "tau", "time step (paper: 1e-4)", [](CellConfig& c) -> double& { return c.dt; }, 0.0, kInf,
      true);
    R("integration", "skin", "d", "Verlet-list skin", [](CellConfig& c) -> double& { return c.skin; }, 0.0, 5.0, true);
    t.push_back({"integration", "sort_every_rebuilds", Kind::integer, "-",
                 "reorder grains by cell every N list builds (0: never)", {},
                 [](CellConfig& c) -> int& { return c.sort_every_rebuilds; }, {}, {}, 0, 1e6});
    R("guard", "max_overlap", "d", "stop if any overlap exceeds this fraction of d",
      [](CellConfig& c) -> double& { return c.guard.max_overlap_ratio; }, 0.0, 0.5, true);
    R("guard", "max_speed", "d / tau", "stop if any grain is faster",
      [](CellConfig& c) -> double& { return c.guard.max_speed; }, 0.0, kInf, true);
    R("guard", "escape_margin", "d", "distance beyond a wall at which a grain counts as escaped",
      [](CellConfig& c) -> double& { return c.guard.escape_margin; }, 0.0, kInf, true);
    R("protocol", "settle_ke_threshold", "m g d", "settled when kinetic energy per grain is below",
      [](CellConfig& c) -> double& { return c.settle_ke_threshold; }, 0.0, kInf, true);
    R("protocol", "settle_max_time", "tau", "give up settling after",
      [](CellConfig& c) -> double& { return c.settle_max_time; }, 0.0, kInf, true);
    R("protocol", "settle_check_interval", "tau", "time between settling checks",
      [](CellConfig& c) -> double& { return c.settle_check_interval; }, 0.0, kInf, true);
    R("protocol", "transient_time", "tau", "driven time discarded before averaging",
      [](CellConfig& c) -> double& { return c.transient_time; }, 0.0, kInf, false);
    R("protocol", "average_time", "tau", "averaging time", [](CellConfig& c) -> double& { return c.average_time; },
      0.0, kInf, true);
    R("protocol", "sample_interval", "tau", "time between samples",
      [](CellConfig& c) -> double& { return c.sample_interval; }, 0.0, kInf, true);
    t.push_back({"protocol", "blocks", Kind::integer, "-", "averaging blocks for the error estimate (>= 2)", {},
                 [](CellConfig& c) -> int& { return c.blocks; }, {}, {}, 2, 1e6});
    R("protocol", "checkpoint_interval", "tau", "checkpoints of the driven stages every (0: none); a repeated run resumes",
      [](CellConfig& c) -> double& { return c.checkpoint_interval; }, 0.0, kInf, false);
    t.back().affects_result = false;  // resumed and uninterrupted runs are bitwise equal (tested)
    R("measurement", "bin_dr", "d", "radial bin width", [](CellConfig& c) -> double& { return c.bin_dr; }, 0.0, kInf,
      true);
    R("measurement", "bin_dh", "d", "height bin width", [](CellConfig& c) -> double& { return c.bin_dh; }, 0.0, kInf,
      true);
    R("measurement", "surface_depth", "d", "thickness of the surface layer for omega(r) at h = H",
      [](CellConfig& c) -> double& { return c.surface_depth; }, 0.0, kInf, true);
    R("measurement", "axis_radius", "d", "radius of the axial column for omega(h) at r = 0",
      [](CellConfig& c) -> double& { return c.axis_radius; }, 0.0, kInf, true);
    R("output", "snapshot_interval", "tau", "H5MD particle snapshots every (0: none)",
      [](CellConfig& c) -> double& { return c.snapshot_interval; }, 0.0, kInf, false);
    t.back().affects_result = false;
    t.push_back({"run", "seed", Kind::seed, "-", "random seed of the packing", {}, {}, {}, {}});
    return t;
  }();
  return table;
}

std::string where(const toml::source_region& s, const std::string& fallback) {
  std::ostringstream os;
  os << (s.path ? *s.path : fallback) << ":" << s.begin.line << ":" << s.begin.column;
  return os.str();
}

[[noreturn]] void fail(const toml::node& n, const std::string& file, const std::string& msg) {
  throw SpecError(where(n.source(), file) + ": " + msg);
}

// Edit distance, for "did you mean" suggestions.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string suggest(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = 4;
  for (const auto& k : known) {
    const std::size_t d = distance(name, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string range_text(const KeyDef& k) {
  std::ostringstream os;
  if (k.lo > -kInf && k.hi < kInf) os << "in " << (k.lo_open ? "(" : "[") << k.lo << ", " << k.hi << "]";
  else if (k.lo > -kInf) os << (k.lo_open ? "> " : ">= ") << k.lo;
  else if (k.hi < kInf) os << "<= " << k.hi;
  return os.str();
}

// Reads a number, or for length keys a string "<x>R_s"; returns the value and whether it is relative.
std::pair<double, bool> read_number(const KeyDef& k, const toml::node& n, const std::string& file) {
  if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) return {*v, false};
  if (k.kind == Kind::length && n.is_string()) {
    const std::string s = *n.value<std::string>();
    const auto pos = s.find("R_s");
    if (pos != std::string::npos && pos + 3 == s.size()) {
      std::size_t used = 0;
      try {
        const double x = std::stod(s.substr(0, pos), &used);
        if (used == pos && pos > 0) return {x, true};
      } catch (const std::exception&) {
      }
    }
    fail(n, file, std::string(k.section) + "." + k.name + ": expected a number of d or a string like \"0.4R_s\", got \"" + s + "\"");
  }
  fail(n, file, std::string(k.section) + "." + k.name + ": expected a number (" + k.unit + ")");
}

struct Applied {
  std::set<std::string> set_keys;
  std::vector<std::pair<const KeyDef*, std::pair<double, const toml::node*>>> relative;  // x R_s values
};

void apply_key(const KeyDef& k, const toml::node& n, const std::string& file, CellConfig& c, Applied& applied) {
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
    case Kind::seed: {
      auto v = n.value<std::int64_t>();
      if (!n.is_integer() || !v || *v < 0) fail(n, file, full + ": expected a non-negative integer");
      c.seed = static_cast<std::uint64_t>(*v);
      break;
    }
  }
  applied.set_keys.insert(full);
}

void apply_table(const toml::table& root, const std::string& file, CellConfig& c, Applied& applied) {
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

// "section.key=value" as a one-line TOML document, so values are typed exactly as in files.
toml::table override_table(const std::string& text) {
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

void check_consistency(const CellConfig& c, const std::string& file) {
  auto bad = [&](const std::string& msg) { throw SpecError(file + ": " + msg); };
  if (c.outer_radius <= c.split_radius + c.bottom_diameter)
    bad("geometry.outer_radius (" + std::to_string(c.outer_radius) + " d) must exceed geometry.split_radius + one bottom grain (" +
        std::to_string(c.split_radius + c.bottom_diameter) + " d)");
  if (c.fill_height < 0.5 * c.diameter) bad("geometry.fill_height must be at least half a grain diameter");
  // Stability: resolve a Hertz contact between the smallest grains at an impact of 3 sqrt(g d)
  // (settling grains reach that) with at least ~15 steps.
  const double d_min = c.diameter * (1.0 - c.polydispersity);
  const double tc = StabilityGuard::contact_time(c.contact, 3.0, 0.5 * d_min * d_min * d_min, d_min);
  if (c.dt > tc / 15.0) {
    std::ostringstream os;
    os << "integration.dt = " << c.dt << " tau is too large for k_n = " << c.contact.k_n << ": a contact at 3 d/tau lasts "
       << tc << " tau and needs >= 15 steps, so dt <= " << tc / 15.0;
    bad(os.str());
  }
  if (c.contact.k_t == 0.0 && (c.contact.mu > 0.0 || c.contact.mu_wall > 0.0))
    bad("contact.k_t = 0 cannot carry friction: set contact.mu = contact.mu_wall = 0 for frictionless grains, or k_t > 0");
  if (c.sample_interval < c.dt) bad("protocol.sample_interval must be at least integration.dt");
  if (c.average_time < c.blocks * c.sample_interval)
    bad("protocol.average_time must hold at least protocol.blocks samples (blocks * sample_interval)");
  if (c.bin_dr >= c.outer_radius) bad("measurement.bin_dr must be smaller than the cell radius");
}

std::string format_value(const KeyDef& k, const CellConfig& c0) {
  CellConfig& c = const_cast<CellConfig&>(c0);
  std::ostringstream os;
  os.precision(17);
  switch (k.kind) {
    case Kind::real:
    case Kind::length: {
      // The shortest text that reads back as the same double (so 29.2, not 29.199999999999999).
      char buf[64];
      const double x = k.real(c);
      const bool plain = x == 0.0 || (std::fabs(x) >= 1e-5 && std::fabs(x) < 1e16);
      const auto end =
          std::to_chars(buf, buf + sizeof buf, x, plain ? std::chars_format::fixed : std::chars_format::scientific).ptr;
      std::string text(buf, end);
      if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
      os << text;
      break;
    }
    case Kind::integer: os << k.integer(c); break;
    case Kind::boolean: os << (k.boolean(c) ? "true" : "false"); break;
    case Kind::text: os << "\"" << k.text(c) << "\""; break;
    case Kind::seed: os << c.seed; break;
  }
  return os.str();
}

std::string resolved_text(const CellConfig& c, bool result_keys_only = false) {
  std::ostringstream os;
  std::string section;
  for (const auto& k : keys()) {
    if (result_keys_only && !k.affects_result) continue;
    if (section != k.section) {
      os << (section.empty() ? "" : "\n") << "[" << k.section << "]\n";
      section = k.section;
    }
    os << k.name << " = " << format_value(k, c) << "\n";
  }
  return os.str();
}

// FNV-1a, 64 bit (Fowler, Noll, Vo): deterministic everywhere, enough to tell specs apart.
std::string run_id_of(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

namespace {
toml::table parse_layer(const std::string& text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw SpecError(where(e.source(), name) + ": " + std::string(e.description()));
  }
}
}  // namespace

ResolvedSpec parse_cell_spec(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                             const std::vector<SpecLayer>& presets) {
  CellConfig c;
  Applied applied;
  std::vector<toml::table> layers;  // kept alive: queued relative values point into their nodes
  layers.reserve(presets.size() + 1);
  layers.push_back(parse_layer(text, name));
  apply_table(layers.back(), name, c, applied);
  std::string source = name;
  for (const auto& preset : presets) {
    layers.push_back(parse_layer(preset.text, preset.name));
    apply_table(layers.back(), preset.name, c, applied);
    source += " + " + preset.name;
  }
  std::vector<toml::table> override_tables;
  for (const auto& o : overrides) override_tables.push_back(override_table(o));
  for (const auto& t : override_tables) apply_table(t, name, c, applied);

  // Lengths given relative to R_s, now that R_s is known.
  for (const auto& [def, val] : applied.relative) {
    const double x = val.first * c.split_radius;
    if (!std::isfinite(x) || x < def->lo || (def->lo_open && x == def->lo) || x > def->hi)
      fail(*val.second, name, std::string(def->section) + "." + def->name + ": must be " + range_text(*def));
    def->real(c) = x;
  }
  if (!applied.set_keys.count("geometry.outer_radius")) c.outer_radius = 1.3018 * c.split_radius;
  if (!applied.set_keys.count("contact.k_t")) c.contact.k_t = 2.0 / 7.0 * c.contact.k_n;
  check_consistency(c, source);
  return {c, resolved_text(c), source, run_id_of(resolved_text(c, true))};
}

namespace {
std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SpecError(path + ":1:1: cannot open the spec file");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}
}  // namespace

ResolvedSpec load_cell_spec(const std::string& path, const std::vector<std::string>& overrides,
                            const std::vector<std::string>& presets) {
  std::vector<SpecLayer> layers;
  for (const auto& p : presets) layers.push_back({read_file(p), p});
  return parse_cell_spec(read_file(path), path, overrides, layers);
}

std::string describe_keys() {
  std::ostringstream os;
  const CellConfig defaults;
  for (const auto& k : keys())
    os << k.section << "." << k.name << " [" << k.unit << "] default " << format_value(k, defaults) << ": " << k.help << "\n";
  return os.str();
}

}  // namespace dem::spec
