// Grains forced into the bottom layer at the split (r = R_s), where in an independent code (LAMMPS) on
// this scene grains sink into holes of the frozen layer, are ground between rotating and resting frozen
// grains, shot out and lost within a few hundred tau.
#include <cmath>

#include "core/rng.hpp"
#include "hard/scenarios.hpp"
#include "hard/scene_tools.hpp"
#include "scene/cell_bottom.hpp"
#include "scene/cell_run.hpp"
#include "scene/insertion.hpp"

namespace dem::hard {

namespace {

const char* kGround = "grain ground at the split between rotating and resting bottom grains";

// The bottom of `c`, `grains` poured over it from z_min, and (wedge >= 0) first one grain pressed into
// the seam at (R_s, 0) with overlap `wedge` d against the nearest bottom grain.
Simulation split_scene(const scene::CellConfig& c, std::size_t grains, double wedge, bool sparse) {
  ParticleStore p;
  Rng rng(c.seed);
  scene::add_cell_bottom(p, c, rng);
  if (sparse) {  // every other grain of the band |r - R_s| < 1.5 d removed: holes a grain drops through
    std::vector<bool> keep(p.size(), true);
    int near_split = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(std::hypot(p.x[i].x, p.x[i].y) - c.split_radius) < 1.5) keep[i] = (near_split++ % 2 == 0);
    p.remove_if_not(keep);
  }
  const auto n_bottom = static_cast<std::uint32_t>(p.size());
  double z_min = 0.6;
  if (wedge >= 0.0) {
    double rho = 1e9;  // horizontal distance from (R_s, 0) to the nearest bottom centre
    double zc = -0.5;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double h = std::hypot(p.x[i].x - c.split_radius, p.x[i].y);
      if (h < rho) rho = h, zc = p.x[i].z;
    }
    const double z = zc + std::sqrt(std::max(0.0, 1.0 - rho * rho)) - wedge;
    p.add({c.split_radius, 0, z}, {}, 1.0, Family::mobile, n_bottom);
    z_min = z + 1.2;
  }
  scene::InsertionParams ins;
  ins.container_radius = c.outer_radius;
  ins.z_min = z_min;
  ins.count = grains;
  scene::insert_grains(p, ins, rng, static_cast<std::uint32_t>(p.size()));
  return Simulation(std::move(p), scene::simulation_params(c));
}

scene::CellConfig split_cell(const Params& params) {
  scene::CellConfig c;
  c.split_radius = params.number("split_radius");
  c.outer_radius = 1.3018 * c.split_radius;
  c.bottom = params.word("bottom");
  c.seed = static_cast<std::uint64_t>(params.number("seed"));
  return c;
}

// Stable: no mobile centre below the frozen centres' plane (z = -d_b/2), overlaps below max_overlap.
// Stopped: the diagnosis names the grinding at the split and proposes no time step.
Outcome judge_split(const Watch& w, double max_overlap, Outcome o) {
  o.worst = w.max_overlap;
  o.limit = max_overlap;
  o.steps += w.steps;
  o.measured = {{"lowest mobile centre z (d)", w.lowest}, {"max speed (d/tau)", w.max_speed}};
  if (w.stop) {
    o.stopped = true;
    o.diagnosis = *w.stop;
    o.kept = w.stop->find(kGround) != std::string::npos && w.stop->find("try dt") == std::string::npos;
  } else {
    o.kept = w.finite && w.max_overlap < max_overlap && w.lowest > -0.5;
  }
  return o;
}

Outcome wedged(const Params& params, long steps) {
  const scene::CellConfig c = split_cell(params);
  Simulation sim = split_scene(c, static_cast<std::size_t>(params.number("grains")), params.number("wedge_overlap"), false);
  Outcome o;
  o.invariant = "every mobile centre above the frozen centres' plane and overlaps < max_overlap, or a stop naming the "
                "grinding at the split without a time-step suggestion";
  const long settle = static_cast<long>(params.number("settle_steps"));
  Watch w = run_watched(sim, settle);
  if (!w.stop) {
    sim.start_drive(params.number("omega"));
    Watch driven = run_watched(sim, steps);
    driven.max_overlap = std::max(driven.max_overlap, w.max_overlap);
    driven.lowest = std::min(driven.lowest, w.lowest);
    driven.steps += w.steps;
    w = driven;
  }
  return judge_split(w, params.number("max_overlap"), o);
}

Outcome sparse(const Params& params, long steps) {
  const scene::CellConfig c = split_cell(params);
  Simulation sim = split_scene(c, static_cast<std::size_t>(params.number("grains")), -1.0, true);
  Outcome o;
  o.invariant = "a stop naming the grinding at the split, without a time-step suggestion";
  Watch w = run_watched(sim, static_cast<long>(params.number("settle_steps")));
  if (!w.stop) {
    sim.start_drive(params.number("omega"));
    const long settled = w.steps;
    w = run_watched(sim, steps);
    w.steps += settled;
  }
  o = judge_split(w, params.number("max_overlap"), o);
  if (!w.stop) o.kept = false;  // the holes must grind a grain: a quiet run means the guard missed it
  return o;
}

std::vector<ParamDef> split_params(double omega, double grains) {
  return {{"split_radius", false, 4.0, "", "R_s, d (R_out = 1.3018 R_s)"},
          {"bottom", true, 0.0, "rings", "the frozen bottom: \"rings\" or \"random\"", {"rings", "random"}},
          {"grains", false, grains, "", "mobile grains poured over the bottom"},
          {"omega", false, omega, "", "disk angular velocity, sqrt(g/d)"},
          {"settle_steps", false, 30000, "", "steps the poured grains fall and settle before the drive starts"},
          {"max_overlap", false, 0.02, "", "largest overlap / d a stable run may reach"},
          {"seed", false, 5, "", "random seed of the bottom and the pour"}};
}

}  // namespace

Scenario wedged_at_split_scenario() {
  auto params = split_params(0.1, 250);
  params.push_back({"wedge_overlap", false, 0.02, "", "overlap / d of the grain pressed into the seam at (R_s, 0)"});
  return {"wedged_at_split",
          "one grain pressed into the bottom's seam at (R_s, 0), a pack poured over it, the disk driven",
          params, &wedged};
}

Scenario sparse_split_scenario() {
  return {"sparse_split",
          "the bottom made sparse around r = R_s (holes a grain drops into), a pack poured, the disk driven fast",
          split_params(0.5, 300), &sparse};
}

}  // namespace dem::hard
