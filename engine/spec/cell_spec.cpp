#include "spec/cell_spec.hpp"


#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "scene/initial_state.hpp"
#include "sim/stability_guard.hpp"
#include "spec/toml_support.hpp"

namespace dem::spec {

namespace {

using detail::fail;
using detail::parse_document;
using detail::read_text_file;
using detail::relative_to_split_radius;
using detail::suggest;
using detail::where;
using scene::CellConfig;
using scene::InitialSource;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Everything a spec sets: the cell, where its grains come from, and the sweep over fill heights.
struct Values {
  CellConfig cell;
  scene::InitialSpec initial;
  std::string initial_source = "settle";
  std::vector<double> sweep_heights = {};
  int realisations = 1;
  bool check_dt = true;  // integration.check_dt: refuse a dt too large for the contact time
  std::string target_error;  // protocol.target_error as written ("R_c=0.005"); parsed into the cell
};

// The observables protocol.target_error can name (the figure numbers of a run's analysis), with the
// short names accepted for them.
const std::vector<std::pair<std::string, std::string>> kTargetNames = {
    {"R_c_over_Rs", "R_c"}, {"W_over_Rs", "W"}, {"omega0_over_Omega", "omega0"}, {"amplitude", "A"},
    {"a", "a"}, {"sigma_over_Rs", "sigma"}};

enum class Kind { real, length, integer, boolean, text, seed, path, type_map, length_list };

// What a key can change: the result of a run (its id), and the shared settled pack (the pack id).
struct Affects {
  bool result = true;
  bool pack = true;
};
constexpr Affects kRunOnly{true, false};     // e.g. the fill height: the pack is cut at it, not built with it
constexpr Affects kNeither{false, false};    // output cadence, sweeps: provably not the physics of a run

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

KeyDef real(const char* s, const char* n, const char* unit, const char* help, std::function<double&(Values&)> f,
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
      [](Values& v) -> double& { return v.cell.split_radius; }, 1.0, kInf, false);
    R("geometry", "outer_radius", "d or \"xR_s\"", "R_out, radius of the cylinder wall (paper: 1.3018R_s)",
      [](Values& v) -> double& { return v.cell.outer_radius; }, 0.0, kInf, true, Kind::length);
    R("geometry", "fill_height", "d or \"xR_s\"", "H, fill height: grains with centres above are trimmed",
      [](Values& v) -> double& { return v.cell.fill_height; }, 0.0, kInf, true, Kind::length);
    R("geometry", "bottom_diameter", "d", "diameter of the frozen bottom grains",
      [](Values& v) -> double& { return v.cell.bottom_diameter; }, 0.5, 2.0, false);
    {
      KeyDef k{"geometry", "bottom", Kind::text, "-",
               "the rough bottom: \"rings\" (frozen grains in concentric rings) or \"random\" (the floor layer of a "
               "settled random pack, holes filled); tops at h = 0 either way",
               {}, {}, {}, [](Values& v) -> std::string& { return v.cell.bottom; }};
      k.choices = {"rings", "random"};
      t.push_back(k);
    }
    t.push_back({"geometry", "floor", Kind::boolean, "-", "flat frictional floor under the bottom layer", {}, {},
                 [](Values& v) -> bool& { return v.cell.floor; }, {}});
    R("grains", "diameter", "d", "mean grain diameter", [](Values& v) -> double& { return v.cell.diameter; }, 0.5, 2.0,
      false);
    R("grains", "polydispersity", "-", "diameters uniform in [d(1-p), d(1+p)]",
      [](Values& v) -> double& { return v.cell.polydispersity; }, 0.0, 0.5, false);
    {
      KeyDef k{"contact", "normal_law", Kind::text, "-", "\"hertz\" (Silbert et al. 2001) or \"hooke\"", {}, {}, {},
               [](Values& v) -> std::string& { return v.cell.contact.normal_law; }};
      k.choices = {"hertz", "hooke"};
      t.push_back(k);
    }
    R("contact", "k_n", "m g / d", "normal stiffness", [](Values& v) -> double& { return v.cell.contact.k_n; }, 0.0, kInf,
      true);
    R("contact", "k_t", "m g / d", "tangential stiffness (default 2/7 k_n)",
      [](Values& v) -> double& { return v.cell.contact.k_t; }, 0.0, kInf, false);
    R("contact", "gamma_n", "sqrt(g/d)", "normal damping (0: none)",
      [](Values& v) -> double& { return v.cell.contact.gamma_n; }, 0.0, kInf, false);
    R("contact", "gamma_t", "sqrt(g/d)", "tangential damping (0: none)",
      [](Values& v) -> double& { return v.cell.contact.gamma_t; }, 0.0, kInf, false);
    R("contact", "mu", "-", "grain-grain friction coefficient (0: frictionless)",
      [](Values& v) -> double& { return v.cell.contact.mu; }, 0.0, 10.0, false);
    R("contact", "mu_wall", "-", "grain-wall friction coefficient",
      [](Values& v) -> double& { return v.cell.contact.mu_wall; }, 0.0, 10.0, false);
    {
      KeyDef k{"contact", "tangential", Kind::text, "-",
               "the tangential law: \"spring\" (Silbert et al. 2001: an elastic spring k_t with history, Coulomb-capped) "
               "or \"viscous\" (no history: F_t = -gamma_t m_eff v_t, capped; needs contact.gamma_t > 0)",
               {}, {}, {}, [](Values& v) -> std::string& { return v.cell.contact.tangential; }};
      k.choices = {"spring", "viscous"};
      k.id_default = "\"spring\"";
      t.push_back(k);
    }
    R("drive", "omega", "sqrt(g/d)", "angular velocity of the inner disk (paper: 0.014)",
      [](Values& v) -> double& { return v.cell.omega; }, -kInf, kInf, false);
    R("drive", "gravity", "g", "gravitational acceleration along -z",
      [](Values& v) -> double& { return v.cell.gravity; }, 0.0, kInf, false);
    R("integration", "dt", "tau", "time step (paper: 1e-4)", [](Values& v) -> double& { return v.cell.dt; }, 0.0, kInf,
      true);
    t.push_back({"integration", "check_dt", Kind::boolean, "-",
                 "refuse a dt above the contact time / 15 (false: let the stability guard judge the run; the accuracy "
                 "study's dt edge)", {}, {}, [](Values& v) -> bool& { return v.check_dt; }, {}});
    t.back().affects = kNeither;  // a dt the check passes runs alike either way
    R("integration", "skin", "d", "Verlet-list skin", [](Values& v) -> double& { return v.cell.skin; }, 0.0, 5.0, true);
    t.push_back({"integration", "sort_every_rebuilds", Kind::integer, "-",
                 "reorder grains by cell every N list builds (0: never)", {},
                 [](Values& v) -> int& { return v.cell.sort_every_rebuilds; }, {}, {}, 0, 1e6});
    R("guard", "max_overlap", "d", "stop if any overlap exceeds this fraction of d",
      [](Values& v) -> double& { return v.cell.guard.max_overlap_ratio; }, 0.0, 0.5, true);
    R("guard", "max_speed", "d / tau", "stop if any grain is faster",
      [](Values& v) -> double& { return v.cell.guard.max_speed; }, 0.0, kInf, true);
    R("guard", "escape_margin", "d", "distance beyond a wall at which a grain counts as escaped",
      [](Values& v) -> double& { return v.cell.guard.escape_margin; }, 0.0, kInf, true);
    R("protocol", "settle_ke_threshold", "m g d", "settled when kinetic energy per grain is below",
      [](Values& v) -> double& { return v.cell.settle_ke_threshold; }, 0.0, kInf, true);
    R("protocol", "settle_max_time", "tau", "give up settling after",
      [](Values& v) -> double& { return v.cell.settle_max_time; }, 0.0, kInf, true);
    R("protocol", "settle_check_interval", "tau", "time between settling checks",
      [](Values& v) -> double& { return v.cell.settle_check_interval; }, 0.0, kInf, true);
    R("protocol", "transient_time", "tau", "driven time discarded before averaging",
      [](Values& v) -> double& { return v.cell.transient_time; }, 0.0, kInf, false);
    R("protocol", "average_time", "tau", "averaging time", [](Values& v) -> double& { return v.cell.average_time; },
      0.0, kInf, true);
    R("protocol", "sample_interval", "tau", "time between samples",
      [](Values& v) -> double& { return v.cell.sample_interval; }, 0.0, kInf, true);
    t.push_back({"protocol", "target_error", Kind::text, "-",
                 "keep averaging, in fixed blocks, until the within-run (blocking) error of this observable is at most "
                 "the value: \"R_c=0.005\" (R_c/R_s; also W, omega0, A, a, sigma, or their full names R_c_over_Rs ...); "
                 "protocol.average_time is the least averaged, protocol.max_average_time the most (\"\": off)",
                 {}, {}, {}, [](Values& v) -> std::string& { return v.target_error; }});
    t.back().id_default = "\"\"";
    R("protocol", "max_average_time", "tau", "with protocol.target_error: the longest averaging (0: 10 x average_time); "
      "reaching it without the target fails the run, its run.h5 kept",
      [](Values& v) -> double& { return v.cell.max_average_time; }, 0.0, kInf, false);
    t.back().id_default = "0.0";
    t.push_back({"protocol", "blocks", Kind::integer, "-", "equal blocks of the fixed-block error kept for comparison (*_err_fixed); the reported errors come from the blocking analysis (>= 2)", {},
                 [](Values& v) -> int& { return v.cell.blocks; }, {}, {}, 2, 1e6});
    R("protocol", "checkpoint_interval", "tau", "checkpoints of the driven stages every (0: none); a repeated run resumes",
      [](Values& v) -> double& { return v.cell.checkpoint_interval; }, 0.0, kInf, false);
    t.back().affects = kNeither;  // resumed and uninterrupted runs are bitwise equal (tested)
    R("measurement", "bin_dr", "d", "radial bin width", [](Values& v) -> double& { return v.cell.bin_dr; }, 0.0, kInf,
      true);
    R("measurement", "bin_dh", "d", "height bin width", [](Values& v) -> double& { return v.cell.bin_dh; }, 0.0, kInf,
      true);
    R("measurement", "surface_depth", "d", "thickness of the surface layer for omega(r) at h = H",
      [](Values& v) -> double& { return v.cell.surface_depth; }, 0.0, kInf, true);
    R("measurement", "axis_radius", "d", "radius of the axial column for omega(h) at r = 0",
      [](Values& v) -> double& { return v.cell.axis_radius; }, 0.0, kInf, true);
    R("output", "snapshot_interval", "tau", "H5MD particle snapshots every (0: none)",
      [](Values& v) -> double& { return v.cell.snapshot_interval; }, 0.0, kInf, false);
    t.back().affects = kNeither;
    t.push_back({"run", "seed", Kind::seed, "-", "random seed of the packing", {}, {}, {}, {}});
    {
      KeyDef k{"initial", "source", Kind::text, "-",
               "where the grains come from: \"settle\" (insert and settle at H), \"pack\" (cut the shared settled pack "
               "of this geometry, law and seed at H), \"state\" (an earlier run's DIR/state.h5), \"lammps\" (a LAMMPS "
               "data file, atom_style sphere)",
               {}, {}, {}, [](Values& v) -> std::string& { return v.initial_source; }};
      k.choices = {"settle", "pack", "state", "lammps"};
      t.push_back(k);
    }
    t.push_back({"initial", "file", Kind::path, "path",
                 "source \"state\" or \"lammps\": the file, relative to the spec that names it (to the working directory "
                 "for --set); its content is part of the run id",
                 {}, {}, {}, [](Values& v) -> std::string& { return v.initial.file; }});
    R("initial", "pack_height", "d or \"xR_s\"", "source \"pack\": fill height the shared pack is settled at (>= every H cut from it; default 1.2R_s)",
      [](Values& v) -> double& { return v.initial.pack_height; }, 0.0, kInf, true, Kind::length);
    {
      KeyDef k{"initial", "types", Kind::type_map, "-",
               "source \"lammps\": atom type -> family, e.g. { 1 = \"mobile\", 2 = \"frozen\" } (\"frozen\": rotating "
               "with the disk if r < R_s, else at rest; or \"frozen_rotating\", \"frozen_static\")", {}, {}, {}, {}};
      k.types = [](Values& v) -> std::map<int, std::string>& { return v.initial.lammps_types; };
      k.choices = {"mobile", "frozen", "frozen_rotating", "frozen_static"};
      t.push_back(k);
    }
    {
      KeyDef k{"sweep", "fill_heights", Kind::length_list, "d or \"xR_s\"",
               "the fill heights H of a study (experiments/sweep.toml): one run each; figure specs pick from them", {}, {}, {}, {}};
      k.list = [](Values& v) -> std::vector<double>& { return v.sweep_heights; };
      k.lo = 0.0;
      k.lo_open = true;
      t.push_back(k);
    }
    t.push_back({"study", "realisations", Kind::integer, "-",
                 "independent realisations of every fill height: each from its own pack, seeded from run.seed and the "
                 "realisation index (the first is run.seed itself); figures and claims pool them", {},
                 [](Values& v) -> int& { return v.realisations; }, {}, {}, 1, 1000});
    // What the shared pack does not depend on: where it is cut, the drive, the driven protocol, the
    // measurement. The initial.* keys enter the ids explicitly (identity_text).
    for (auto& k : t) {
      const std::string sec = k.section, name = k.name;
      if (k.affects.result && (name == "fill_height" || name == "omega" || sec == "measurement" ||
                               (sec == "protocol" && name.rfind("settle_", 0) != 0)))
        k.affects = kRunOnly;
      if (sec == "initial" || sec == "sweep" || sec == "study") k.affects = kNeither;
    }
    return t;
  }();
  return table;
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
  if ((k.kind == Kind::length || k.kind == Kind::length_list) && n.is_string()) {
    const std::string s = *n.value<std::string>();
    if (const auto x = relative_to_split_radius(s)) return {*x, true};
    fail(n, file, std::string(k.section) + "." + k.name + ": expected a number of d or a string like \"0.4R_s\", got \"" + s + "\"");
  }
  fail(n, file, std::string(k.section) + "." + k.name + ": expected a number (" + k.unit + ")");
}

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

// Cross-key checks. Each error is located at the most recently set of the keys it involves (the one a
// user most likely just changed); all defaults: the spec file itself.
void check_consistency(const Values& v, const Applied& applied, const std::string& base_file) {
  const CellConfig& c = v.cell;
  auto bad = [&](std::initializer_list<const char*> involved, const std::string& msg) {
    const Applied::Set* latest = nullptr;
    for (const char* key : involved)
      if (auto it = applied.set_keys.find(key); it != applied.set_keys.end() && (!latest || it->second.order > latest->order))
        latest = &it->second;
    throw SpecError((latest ? latest->where : base_file + ":1:1") + ": " + msg);
  };
  if (c.outer_radius <= c.split_radius + c.bottom_diameter)
    bad({"geometry.outer_radius", "geometry.split_radius", "geometry.bottom_diameter"},
        "geometry.outer_radius (" + std::to_string(c.outer_radius) + " d) must exceed geometry.split_radius + one bottom grain (" +
            std::to_string(c.split_radius + c.bottom_diameter) + " d)");
  if (c.fill_height < 0.5 * c.diameter)
    bad({"geometry.fill_height", "grains.diameter"}, "geometry.fill_height must be at least half a grain diameter");
  // Stability: resolve a Hertz contact between the smallest grains at an impact of 3 sqrt(g d)
  // (settling grains reach that) with at least ~15 steps.
  const double d_min = c.diameter * (1.0 - c.polydispersity);
  const double tc = StabilityGuard::contact_time(c.contact, 3.0, 0.5 * d_min * d_min * d_min, d_min);
  if (v.check_dt && c.dt > tc / 15.0) {
    std::ostringstream os;
    os << "integration.dt = " << c.dt << " tau is too large for k_n = " << c.contact.k_n << ": a contact at 3 d/tau lasts "
       << tc << " tau and needs >= 15 steps, so dt <= " << tc / 15.0;
    bad({"integration.dt", "contact.k_n", "contact.normal_law", "grains.diameter", "grains.polydispersity"}, os.str());
  }
  if (c.contact.viscous() && c.contact.gamma_t == 0.0 && (c.contact.mu > 0.0 || c.contact.mu_wall > 0.0))
    bad({"contact.tangential", "contact.gamma_t"},
        "contact.tangential = \"viscous\" has no spring: its friction is gamma_t m_eff v_t, so it needs contact.gamma_t > 0");
  if (!c.contact.viscous() && c.contact.k_t == 0.0 && (c.contact.mu > 0.0 || c.contact.mu_wall > 0.0))
    bad({"contact.k_t", "contact.mu", "contact.mu_wall"},
        "contact.k_t = 0 cannot carry friction: set contact.mu = contact.mu_wall = 0 for frictionless grains, or k_t > 0");
  if (c.sample_interval < c.dt)
    bad({"protocol.sample_interval", "integration.dt"}, "protocol.sample_interval must be at least integration.dt");
  if (c.average_time < c.blocks * c.sample_interval)
    bad({"protocol.average_time", "protocol.blocks", "protocol.sample_interval"},
        "protocol.average_time must hold at least protocol.blocks samples (blocks * sample_interval)");
  if (c.bin_dr >= c.outer_radius)
    bad({"measurement.bin_dr", "geometry.outer_radius"}, "measurement.bin_dr must be smaller than the cell radius");
  const auto& init = v.initial;
  if (init.source == InitialSource::pack && c.fill_height > init.pack_height)
    bad({"geometry.fill_height", "initial.pack_height", "initial.source"},
        "geometry.fill_height (" + std::to_string(c.fill_height) + " d) must not exceed initial.pack_height (" +
            std::to_string(init.pack_height) + " d): a run is cut from the shared pack");
  if (init.source == InitialSource::pack)
    for (const double h : v.sweep_heights)
      if (h > init.pack_height)
        bad({"sweep.fill_heights", "initial.pack_height"},
            "sweep.fill_heights: " + std::to_string(h) + " d exceeds initial.pack_height (" + std::to_string(init.pack_height) + " d)");
  if ((init.source == InitialSource::state || init.source == InitialSource::lammps) && init.file.empty())
    bad({"initial.source"}, "initial.source = \"" + v.initial_source + "\" needs initial.file");
  if (init.source == InitialSource::lammps && init.lammps_types.empty())
    bad({"initial.source", "initial.types"},
        "initial.source = \"lammps\" needs initial.types (atom type -> family), e.g. { 1 = \"mobile\", 2 = \"frozen\" }");
}

// The shortest text that reads back as the same double (so 29.2, not 29.199999999999999).
std::string format_real(double x) {
  char buf[64];
  const bool plain = x == 0.0 || (std::fabs(x) >= 1e-5 && std::fabs(x) < 1e16);
  const auto end = std::to_chars(buf, buf + sizeof buf, x, plain ? std::chars_format::fixed : std::chars_format::scientific).ptr;
  std::string text(buf, end);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) out += (ch == '"' || ch == '\\') ? std::string("\\") + ch : std::string(1, ch);
  return out + "\"";
}

std::string format_value(const KeyDef& k, const Values& v0) {
  Values& v = const_cast<Values&>(v0);
  std::ostringstream os;
  switch (k.kind) {
    case Kind::real:
    case Kind::length: os << format_real(k.real(v)); break;
    case Kind::integer: os << k.integer(v); break;
    case Kind::boolean: os << (k.boolean(v) ? "true" : "false"); break;
    case Kind::text:
    case Kind::path: os << quoted(k.text(v)); break;
    case Kind::seed: os << v.cell.seed; break;
    case Kind::type_map: {
      os << "{";
      bool first = true;
      for (const auto& [t, fam] : k.types(v)) os << (first ? " " : ", ") << t << " = " << quoted(fam), first = false;
      os << (first ? "}" : " }");
      break;
    }
    case Kind::length_list: {
      os << "[";
      bool first = true;
      for (const double h : k.list(v)) os << (first ? "" : ", ") << format_real(h), first = false;
      os << "]";
      break;
    }
  }
  return os.str();
}

// The spec as TOML: every key, or only those with `want` (the identity of a run or of the pack).
std::string resolved_text(const Values& v, bool (*want)(const KeyDef&) = nullptr) {
  std::ostringstream os;
  std::string section;
  for (const auto& k : keys()) {
    if (want && !want(k)) continue;
    if (want && k.id_default && format_value(k, v) == k.id_default) continue;
    if (section != k.section) {
      os << (section.empty() ? "" : "\n") << "[" << k.section << "]\n";
      section = k.section;
    }
    os << k.name << " = " << format_value(k, v) << "\n";
  }
  return os.str();
}

// Enters every run and pack id: bump it when the step loop computes other bits for the same spec (a
// changed summation order, say), so that runs, packs and checkpoints of the old arithmetic are not
// reused or resumed as if they were this code's. 2: contacts in batches, gravity summed first.
constexpr const char* kStepArithmetic = "\n[engine]\nstep_arithmetic = 2\n";
// Enters every run id (not the pack id): bump it when a run measures or records its fields differently
// for the same spec, so that older run.h5 files are not reused as this code's. 2: errors by blocking
// analysis, correlation times recorded.
constexpr const char* kMeasurement = "\n[engine]\nmeasurement = 3\n";

// FNV-1a, 64 bit (Fowler, Noll, Vo): deterministic everywhere, enough to tell specs apart.
std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 0xcbf29ce484222325ULL) {
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex16(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// What a run's grains start from, as identity text: nothing for "settle" (so ids of settled runs do not
// depend on the [initial] section existing), the pack's height for "pack", a file's content (not its
// name) for "state" and "lammps".
std::string initial_identity(const Values& v, const std::string& located_at) {
  const auto& init = v.initial;
  if (init.source == InitialSource::settle) return "";
  std::string text = "\n[initial]\nsource = " + quoted(v.initial_source) + "\n";
  if (init.source == InitialSource::pack) return text + "pack_height = " + format_real(init.pack_height) + "\n";
  if (!std::filesystem::is_regular_file(init.file))
    throw SpecError(located_at + ": initial.file: cannot read '" + init.file + "'");
  text += "file_content = " + hex16(fnv1a(file_bytes(init.file))) + "\n";
  if (init.source == InitialSource::lammps) {
    for (const auto& [t, fam] : init.lammps_types) text += "type_" + std::to_string(t) + " = " + quoted(fam) + "\n";
    text += "split_radius = " + format_real(v.cell.split_radius) + "\n";
  }
  return text;
}

}  // namespace

ResolvedSpec parse_cell_spec(const std::string& text, const std::string& name, const std::vector<std::string>& overrides,
                             const std::vector<SpecLayer>& presets) {
  Values c;
  Applied applied;
  std::vector<toml::table> layers;  // kept alive: queued relative values point into their nodes
  layers.reserve(presets.size() + 1);
  layers.push_back(parse_document(text, name));
  apply_table(layers.back(), name, c, applied);
  std::string source = name;
  for (const auto& preset : presets) {
    layers.push_back(parse_document(preset.text, preset.name));
    apply_table(layers.back(), preset.name, c, applied);
    source += " + " + preset.name;
  }
  std::vector<toml::table> override_tables;
  for (const auto& o : overrides) override_tables.push_back(override_table(o));
  for (const auto& t : override_tables) apply_table(t, name, c, applied);

  // Lengths given relative to R_s, now that R_s is known.
  const double rs = c.cell.split_radius;
  for (const auto& [def, val] : applied.relative) {
    const double x = val.first * rs;
    if (!std::isfinite(x) || x < def->lo || (def->lo_open && x == def->lo) || x > def->hi)
      fail(*val.second, name, std::string(def->section) + "." + def->name + ": must be " + range_text(*def));
    def->real(c) = x;
  }
  for (const auto& [def, entries] : applied.lists) {
    auto& out = def->list(c);
    out.clear();
    for (const auto& [x, relative, node] : entries) {
      const double h = relative ? x * rs : x;
      if (!std::isfinite(h) || h <= 0.0) fail(*node, name, std::string(def->section) + "." + def->name + ": every height must be > 0");
      out.push_back(h);
    }
  }
  if (!applied.set_keys.count("geometry.outer_radius")) c.cell.outer_radius = 1.3018 * rs;
  if (!applied.set_keys.count("contact.k_t")) c.cell.contact.k_t = c.cell.contact.k_n * 2.0 / 7.0;  // as contact_params.hpp
  c.cell.target_observable.clear();
  c.cell.target_error = 0.0;
  if (!c.target_error.empty()) {
    const std::string at = applied.set_keys.count("protocol.target_error") ? applied.set_keys.at("protocol.target_error").where : name + ":1:1";
    std::string names;
    for (const auto& [full, short_name] : kTargetNames) names += (names.empty() ? "" : ", ") + short_name;
    double x = 0.0;
    if (!parse_target(c.target_error, c.cell.target_observable, x))
      throw SpecError(at + ": protocol.target_error: expected \"<observable>=<error > 0>\" with one of " + names + ", got \"" +
                      c.target_error + "\"");
    c.cell.target_error = x;
    // One physics, one id: "R_c=0.005" and "R_c_over_Rs=5e-3" are the same target.
    c.target_error = c.cell.target_observable + "=" + format_real(x);
    if (c.cell.max_average_time > 0.0 && c.cell.max_average_time < c.cell.average_time)
      throw SpecError((applied.set_keys.count("protocol.max_average_time") ? applied.set_keys.at("protocol.max_average_time").where : at) +
                      ": protocol.max_average_time is below protocol.average_time");
  } else if (c.cell.max_average_time > 0.0) {
    throw SpecError(applied.set_keys.at("protocol.max_average_time").where + ": protocol.max_average_time needs protocol.target_error");
  }
  if (!applied.set_keys.count("initial.pack_height")) c.initial.pack_height = 1.2 * rs;
  const std::vector<std::string> sources = {"settle", "pack", "state", "lammps"};
  c.initial.source = static_cast<InitialSource>(std::find(sources.begin(), sources.end(), c.initial_source) - sources.begin());
  check_consistency(c, applied, name);

  ResolvedSpec r;
  r.config = c.cell;
  r.initial = c.initial;
  r.sweep_heights = c.sweep_heights;
  r.realisations = c.realisations;
  r.text = resolved_text(c);
  r.source = source;
  const auto at = applied.set_keys.count("initial.file") ? applied.set_keys.at("initial.file").where : name + ":1:1";
  r.run_id = hex16(fnv1a(resolved_text(c, [](const KeyDef& k) { return k.affects.result; }) + initial_identity(c, at) +
                         kStepArithmetic + kMeasurement));
  // The pack is the same cell settled at pack_height: its identity is the pack keys plus that height.
  r.pack_id = hex16(fnv1a(resolved_text(c, [](const KeyDef& k) { return k.affects.pack; }) +
                          "\n[pack]\nheight = " + format_real(c.initial.pack_height) + "\n" + kStepArithmetic));
  return r;
}

ResolvedSpec load_cell_spec(const std::string& path, const std::vector<std::string>& overrides,
                            const std::vector<std::string>& presets) {
  std::vector<SpecLayer> layers;
  for (const auto& p : presets) layers.push_back({read_text_file(p), p});
  return parse_cell_spec(read_text_file(path), path, overrides, layers);
}

bool parse_target(const std::string& text, std::string& observable, double& error) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) return false;
  observable = target_observable(text.substr(0, eq));
  const char* e = text.c_str() + text.size();
  const auto r = std::from_chars(text.c_str() + eq + 1, e, error);
  return !observable.empty() && r.ec == std::errc() && r.ptr == e && error > 0.0 && std::isfinite(error);
}

std::string target_observable(const std::string& name) {
  for (const auto& [full, short_name] : kTargetNames)
    if (name == full || name == short_name) return full;
  return "";
}

std::string describe_keys() {
  std::ostringstream os;
  const Values defaults;
  for (const auto& k : keys()) {
    // Which identities the key enters: the run's (a run is redone when it changes) and the shared pack's.
    const char* ids = k.section == std::string("initial") ? "run id (see [initial])"
                      : k.affects.pack                    ? "run id, pack id"
                      : k.affects.result                  ? "run id"
                                                          : "no id";
    os << k.section << "." << k.name << " [" << k.unit << "] default " << format_value(k, defaults) << " {" << ids
       << "}: " << k.help << "\n";
  }
  return os.str();
}

}  // namespace dem::spec
