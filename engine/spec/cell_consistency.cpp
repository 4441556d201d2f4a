#include "spec/cell_consistency.hpp"

#include <sstream>

#include "sim/stability_guard.hpp"
#include "spec/cell_spec.hpp"

namespace dem::spec::detail {

using scene::CellConfig;
using scene::InitialSource;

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
  // Every time is run as a whole number of steps (CellConfig::steps, a long): at most 2^53 of them, so
  // the counts and their sums stay exact and in range (1e300 tau, or dt = 1e-300, overflowed to negative
  // step counts). The longest averaging is 10 x average_time without max_average_time; settling lasts
  // at least 2 tau.
  constexpr double kMaxSteps = 9007199254740992.0;  // 2^53
  struct Time {
    const char* key;
    double value, stepped;  // as set; the time run in steps
    const char* what;
  };
  const Time times[] = {
      {"protocol.settle_max_time", c.settle_max_time, c.settle_max_time, ""},
      {"protocol.settle_check_interval", c.settle_check_interval, c.settle_check_interval, ""},
      {"protocol.transient_time", c.transient_time, c.transient_time, ""},
      {"protocol.average_time", c.average_time, 10.0 * c.average_time, " (the longest averaging is 10 x average_time)"},
      {"protocol.max_average_time", c.max_average_time, c.max_average_time, ""},
      {"protocol.sample_interval", c.sample_interval, c.sample_interval, ""},
      {"protocol.checkpoint_interval", c.checkpoint_interval, c.checkpoint_interval, ""},
      {"output.snapshot_interval", c.snapshot_interval, c.snapshot_interval, ""},
      {"output.observables_interval", c.observables_interval, c.observables_interval, ""},
      {"integration.dt", c.dt, 2.0, " (settling lasts at least 2 tau)"}};
  for (const Time& t : times)
    if (!(t.stepped / c.dt <= kMaxSteps)) {
      std::ostringstream os;
      os << t.key << " = " << t.value << " tau: more than 2^53 steps of integration.dt = " << c.dt << " tau" << t.what;
      bad({t.key, "integration.dt"}, os.str());
    }
  if (c.contact.viscous() && c.contact.gamma_t == 0.0 && (c.contact.mu > 0.0 || c.contact.mu_wall > 0.0))
    bad({"contact.tangential", "contact.gamma_t"},
        "contact.tangential = \"viscous\" has no spring: its friction is gamma_t m_eff v_t, so it needs contact.gamma_t > 0");
  if (c.contact.single_precision() && c.energy_budget)
    bad({"contact.precision", "output.energy_budget"},
        "output.energy_budget tallies each contact one at a time in double: it cannot keep the budget of "
        "contact.precision = \"single\" (set one of them back)");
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

}  // namespace dem::spec::detail
