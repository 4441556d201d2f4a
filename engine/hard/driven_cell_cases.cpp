// A small split-bottom cell settled with the paper's law, then driven with other physics: the disk 10 or
// 100 times faster, friction 0 or 10, no damping, contacts 100 times stiffer. Each must run stable with
// its invariants, or stop with a diagnosis that names the cause; none may produce silent garbage.
#include <algorithm>
#include <cmath>

#include "hard/scenarios.hpp"
#include "hard/scene_tools.hpp"
#include "scene/cell_run.hpp"

namespace dem::hard {

namespace {

Outcome driven_cell(const Params& params, long steps) {
  const scene::CellConfig c = small_cell(params);
  Simulation settled = scene::build_cell(c);  // the paper's law, dt = 1e-4
  SimulationParams sp = scene::simulation_params(c);
  sp.dt = params.number("dt");
  sp.contact.mu = params.number("mu");
  sp.contact.mu_wall = params.number("mu_wall");
  sp.contact.gamma_n = params.number("gamma_n");
  sp.contact.k_n *= params.number("k_n_factor");
  sp.contact.k_t *= params.number("k_n_factor");
  Outcome o;
  o.invariant = "stable: positions, velocities, spins finite, overlaps < max_overlap, every grain inside the cell, "
                "speeds below max_speed (and with budget = 1 the energy budget closed to 1% of the drive work); "
                "or stopped by the guard with its cause";
  Simulation sim(ParticleStore(settled.particles()), sp);
  sim.start_drive(c.omega);
  const bool budget = params.number("budget") != 0.0;
  if (budget) sim.enable_energy_budget();
  // No grain outruns a bounce off the disk's rim (at most twice the rim speed, as off a wall moving at U)
  // plus a free fall through the fill height.
  const double speed_limit = params.number("max_speed") > 0.0 ? params.number("max_speed")
                                                            : 2.0 * c.omega * c.split_radius + std::sqrt(2.0 * c.fill_height);
  const Watch w = run_watched(sim, steps);
  o.steps = w.steps;
  o.worst = w.max_overlap;
  o.limit = params.number("max_overlap");
  o.measured = {{"max speed (d/tau)", w.max_speed},
                {"speed limit (d/tau)", speed_limit},
                {"largest overlap at r (d)", w.worst_r},
                {"largest overlap at z (d)", w.worst_z},
                {"disk rim speed (d/tau)", c.omega * c.split_radius},
                {"lowest centre z (d)", w.lowest},
                {"largest centre r (d)", w.max_radius},
                {"mobile grains", static_cast<double>(sim.particles().n_mobile())},
                {"KE per grain (m g d)", sim.kinetic_energy_per_mobile()}};
  bool closed = true;
  if (budget && sim.energy_budget()) {
    const EnergyBudget& e = *sim.energy_budget();
    const double scale = std::max(std::abs(e.drive_work), 1e-12);
    o.measured.push_back({"drive work (m g d)", e.drive_work});
    o.measured.push_back({"energy residual / drive work", e.residual() / scale});
    closed = std::abs(e.residual()) <= 0.01 * scale;
  }
  if (w.stop) {
    o.stopped = true;
    o.diagnosis = *w.stop;
    o.kept = o.diagnosis.find("run became unstable at step") != std::string::npos &&
             (o.diagnosis.find("try dt <=") != std::string::npos || o.diagnosis.find("ground at the split") != std::string::npos);
  } else {
    std::string broken;
    auto require = [&](bool ok, const std::string& what) {
      if (!ok) broken = join(broken, what);
    };
    require(w.finite, "a non-finite position, velocity or spin");
    require(w.max_overlap < o.limit, "overlap above max_overlap");
    require(w.max_radius < c.outer_radius && w.lowest > 0.0, "a grain outside the cell");
    require(w.max_speed < speed_limit, "a grain faster than the speed limit");
    require(closed, "energy budget not closed to 1% of the drive work");
    o.kept = broken.empty();
    o.broken = broken;
  }
  return o;
}

}  // namespace

Scenario driven_cell_scenario() {
  return {"driven_cell", "a small cell settled with the paper's law, then driven with the case's physics",
          {{"split_radius", false, 4.0, "", "R_s, d"},
           {"fill_height", false, 2.4, "", "H, d"},
           {"omega", false, 0.014, "", "disk angular velocity, sqrt(g/d)"},
           {"mu", false, 0.5, "", "grain friction while driven"},
           {"mu_wall", false, 0.5, "", "wall friction while driven"},
           {"gamma_n", false, 50.0, "", "normal damping while driven, sqrt(g/d)"},
           {"k_n_factor", false, 1.0, "", "k_n and k_t times this while driven"},
           {"dt", false, 1e-4, "", "time step while driven, tau"},
           {"budget", false, 0.0, "", "1: keep the energy budget and require it closed to 1% of the drive work"},
           {"max_overlap", false, 0.02, "", "largest overlap / d a stable run may reach"},
           {"max_speed", false, 0.0, "", "largest speed a stable run may reach, d/tau (0: 2 Omega R_s + sqrt(2 g H))"},
           {"seed", false, 1, "", "random seed of the pack"}},
          &driven_cell};
}

}  // namespace dem::hard
