// Packs that are hard for their own reasons: a tall one (large static overlaps at the bottom), one
// inserted with 20% overlaps, and a 1:3 polydisperse one (the neighbour grid must be sized by the
// largest grain or contacts go missing).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "core/rng.hpp"
#include "hard/scenarios.hpp"
#include "hard/scene_tools.hpp"
#include "scene/cell_run.hpp"
#include "scene/insertion.hpp"

namespace dem::hard {

namespace {

// Tall pack. Hydrostatic estimate at the bottom (Janssen screening ignored, so an upper bound on the mean):
// vertical stress phi rho g H with rho = 6 m / (pi d^3), carried by one grain per d^2: F_h = phi (6/pi) m g H/d,
// and the Hertz overlap of that force, delta_h = (F_h sqrt(d) / k_n)^{2/3}.
Outcome tall_pack(const Params& params, long steps) {
  scene::CellConfig c;
  c.split_radius = params.number("split_radius");
  c.outer_radius = 1.3018 * c.split_radius;
  c.fill_height = params.number("height_over_Rs") * c.split_radius;
  c.seed = static_cast<std::uint64_t>(params.number("seed"));
  Outcome o;
  scene::SettleReport settled;
  std::optional<Simulation> sim;
  o.invariant = "static max overlap <= overlap_factor x the hydrostatic Hertz overlap at the bottom; no grain outside "
                "the cell or below the bottom's top";
  if (auto stop = stop_of([&] { sim.emplace(scene::build_cell(c, &settled)); })) {
    o.stopped = true;
    o.diagnosis = *stop;
    return o;
  }
  const double phi = 0.60;
  const double f_h = phi * 6.0 / std::numbers::pi * c.fill_height;
  const double delta_h = std::pow(f_h / c.contact.k_n, 2.0 / 3.0);
  const Watch w = run_watched(*sim, steps);
  o.steps = w.steps + std::lround(settled.time / c.dt);
  o.worst = sim->last_contacts().max_overlap_ratio / delta_h;
  o.limit = params.number("overlap_factor");
  o.measured = {{"H (d)", c.fill_height},
                {"mobile grains", static_cast<double>(sim->particles().n_mobile())},
                {"hydrostatic overlap delta_h (d)", delta_h},
                {"static max overlap (d)", sim->last_contacts().max_overlap_ratio},
                {"max overlap while held (d)", w.max_overlap},
                {"lowest centre z (d)", w.lowest},
                {"largest centre r (d)", w.max_radius},
                {"settle time (tau)", settled.time}};
  o.stopped = w.stop.has_value();
  o.diagnosis = w.stop.value_or("");
  o.kept = !o.stopped && w.finite && o.worst <= o.limit && w.lowest > 0.0 && w.max_radius < c.outer_radius;
  return o;
}

// Grains on a cubic lattice of spacing (1 - overlap) d: every neighbour pair overlaps by `overlap` d.
Outcome overlapping_start(const Params& params, long steps) {
  const double overlap = params.number("overlap");
  const int side = static_cast<int>(params.number("side"));
  ParticleStore p;
  const double a = 1.0 - overlap;
  std::uint32_t id = 0;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k) p.add({i * a, j * a, 1.0 + k * a}, {}, 1.0, Family::mobile, id++);
  SimulationParams sp;
  sp.walls.floor = walls::PlaneWall{0.0};
  Outcome o;
  o.invariant = "refused before the first step with a message naming the overlap, the step and a grain";
  std::optional<Simulation> sim;
  const auto stop = stop_of([&] {
    sim.emplace(std::move(p), sp);
    sim->run(steps);
  });
  o.steps = sim ? sim->step() : 0;
  o.worst = overlap;
  o.limit = sp.guard.max_overlap_ratio;
  o.stopped = stop.has_value();
  o.diagnosis = stop.value_or("");
  o.kept = o.stopped && !sim && o.diagnosis.find("overlap") != std::string::npos &&
           o.diagnosis.find("at step 0") != std::string::npos && o.diagnosis.find("grain id") != std::string::npos;
  return o;
}

// Touching pairs by brute force (every pair), against the pairs the neighbour list holds.
long missed_contacts(const Simulation& sim) {
  const ParticleStore& p = sim.particles();
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  const auto& first = sim.neighbors().first();
  const auto& second = sim.neighbors().second();
  for (std::size_t k = 0; k < first.size(); ++k)
    listed.insert({std::min(p.id[first[k]], p.id[second[k]]), std::max(p.id[first[k]], p.id[second[k]])});
  long missed = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (is_frozen(p.family[i]) && is_frozen(p.family[j])) continue;
      const double reach = p.radius[i] + p.radius[j];
      if (norm2(p.x[i] - p.x[j]) < reach * reach &&
          !listed.count({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])}))
        ++missed;
    }
  return missed;
}

Outcome polydisperse(const Params& params, long steps) {
  scene::InsertionParams ins;
  ins.container_radius = params.number("radius");
  ins.z_min = 1.0;
  ins.count = static_cast<std::size_t>(params.number("grains"));
  ins.polydispersity = params.number("polydispersity");
  ins.speed = 1.0;
  PouredGas gas = poured_gas(ins, static_cast<std::uint64_t>(params.number("seed")), 1e-4);
  Simulation sim(std::move(gas.grains), gas.params);
  Outcome o;
  o.invariant = "no touching pair missing from the neighbour list (brute force over all pairs), at every check";
  const long every = std::max(1L, steps / static_cast<long>(params.number("checks")));
  long missed = 0, checks = 0, contacts = 0;
  double d_min = 1e9, d_max = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    d_min = std::min(d_min, 2 * sim.particles().radius[i]), d_max = std::max(d_max, 2 * sim.particles().radius[i]);
  for (long done = 0; done < steps && !o.stopped; done += every) {
    const Watch w = run_watched(sim, std::min(every, steps - done));
    o.steps += w.steps;
    if (w.stop) o.stopped = true, o.diagnosis = *w.stop;
    missed += missed_contacts(sim);
    contacts += sim.last_contacts().contacts;
    ++checks;
  }
  o.worst = static_cast<double>(missed);
  o.limit = 0.0;
  o.measured = {{"checks", static_cast<double>(checks)}, {"contacts seen at checks", static_cast<double>(contacts)},
                {"d_max / d_min", d_max / d_min}};
  o.kept = !o.stopped && missed == 0 && contacts > 0;
  return o;
}

}  // namespace

Scenario tall_pack_scenario() {
  return {"tall_pack", "a cell filled to H = height_over_Rs x R_s, settled by the run protocol, then held",
          {{"split_radius", false, 4.0, "", "R_s, d"},
           {"height_over_Rs", false, 2.0, "", "H / R_s"},
           {"overlap_factor", false, 5.0, "", "bound on static max overlap / hydrostatic Hertz overlap"},
           {"seed", false, 1, "", "random seed of the pour"}},
          &tall_pack};
}

Scenario overlapping_start_scenario() {
  return {"overlapping_start", "grains inserted on a lattice with every neighbour pair overlapping",
          {{"overlap", false, 0.2, "", "overlap / d of each neighbour pair"},
           {"side", false, 4, "", "grains along each edge of the cubic lattice"}},
          &overlapping_start};
}

Scenario polydisperse_contacts_scenario() {
  return {"polydisperse_contacts", "a polydisperse gas poured into a cylinder, the list checked by brute force",
          {{"grains", false, 400, "", "grains"},
           {"polydispersity", false, 0.5, "", "diameters uniform in [1 - p, 1 + p] d (0.5: 1:3)"},
           {"radius", false, 6.0, "", "cylinder radius, d"},
           {"checks", false, 20, "", "brute-force checks over the run"},
           {"seed", false, 9, "", "random seed"}},
          &polydisperse};
}

}  // namespace dem::hard
