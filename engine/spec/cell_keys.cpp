#include "spec/cell_keys.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "spec/cell_spec.hpp"

namespace dem::spec {
namespace detail {

const std::vector<std::pair<std::string, std::string>> kTargetNames = {
    {"R_c_over_Rs", "R_c"}, {"W_over_Rs", "W"}, {"omega0_over_Omega", "omega0"}, {"amplitude", "A"},
    {"a", "a"}, {"sigma_over_Rs", "sigma"}};

namespace {

constexpr Affects kRunOnly{true, false};     // e.g. the fill height: the pack is cut at it, not built with it
constexpr Affects kNeither{false, false};    // output cadence, sweeps: provably not the physics of a run

KeyDef real(const char* s, const char* n, const char* unit, const char* help, std::function<double&(Values&)> f,
            double lo, double hi, bool lo_open, Kind kind = Kind::real) {
  KeyDef k{s, n, kind, unit, help, std::move(f), {}, {}, {}};
  k.lo = lo;
  k.hi = hi;
  k.lo_open = lo_open;
  return k;
}

}  // namespace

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
    {
      KeyDef k{"contact", "precision", Kind::text, "-",
               "arithmetic of the grain-grain contact laws: \"double\", or \"single\" (mixed precision: each pair's "
               "centre difference taken in double and rounded, the law in float lanes, twice as many contacts per "
               "instruction, forces summed in double; walls stay double; not with output.energy_budget). The "
               "accuracy study's `precision` row measures what it changes",
               {}, {}, {}, [](Values& v) -> std::string& { return v.cell.contact.precision; }};
      k.choices = {"double", "single"};
      k.id_default = "\"double\"";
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
    R("output", "observables_interval", "tau",
      "time series of the driven stages every (run.h5 /observables: kinetic energy, contacts, overlaps, coordination, "
      "disk torque, omega_0 and the surface omega at 0.5, 1 and 1.2 R_s; the steady-state check; 0: none)",
      [](Values& v) -> double& { return v.cell.observables_interval; }, 0.0, kInf, false);
    t.back().affects = kNeither;  // measured from the trajectory, never changing it (tested)
    t.push_back({"output", "energy_budget", Kind::boolean, "-",
                 "keep the energy budget of the driven stages (drive work, damping, sliding, kinetic, gravity, "
                 "elastic; run.h5 /energy): the same trajectory, bit for bit, on the one-contact force path "
                 "(serial runs only)",
                 {}, {}, [](Values& v) -> bool& { return v.cell.energy_budget; }, {}});
    t.back().affects = kRunOnly;
    t.back().id_default = "false";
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
std::string resolved_text(const Values& v, bool (*want)(const KeyDef&)) {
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
}  // namespace detail

using detail::format_value;
using detail::keys;
using detail::kTargetNames;
using detail::Values;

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
