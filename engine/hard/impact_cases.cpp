// Grazing frictional impacts on the cylinder wall or the floor: one spinning grain meets the wall at a
// shallow angle, slides and rolls along it and leaves. No gravity, so its kinetic energy (translational
// + rotational) may only fall: the dashpot and Coulomb slip dissipate, and the springs hold nothing once
// the grain has left. The tolerance 1e-6 of the energy allows for velocity Verlet's O((dt/t_c)^2) error
// over a contact of ~200 steps, which at these angles is far smaller.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/rng.hpp"
#include "hard/scenarios.hpp"
#include "hard/scene_tools.hpp"

namespace dem::hard {

namespace {

double kinetic(const ParticleStore& p) {
  return 0.5 * p.mass[0] * norm2(p.v[0]) + 0.5 / p.inv_inertia[0] * norm2(p.w[0]);
}

Outcome grazing(const Params& params, long steps) {
  const bool floor = params.word("wall") == "floor";
  const double R = 5.0, v = params.number("speed");
  const int impacts = static_cast<int>(params.number("impacts"));
  SimulationParams sp;
  sp.gravity = {0, 0, 0};
  sp.contact.gamma_n = params.number("gamma_n");
  sp.contact.mu = sp.contact.mu_wall = params.number("mu");
  if (floor) sp.walls.floor = walls::PlaneWall{0.0};
  else sp.walls.cylinder = walls::CylinderWall{R};
  Rng rng(static_cast<std::uint64_t>(params.number("seed")));
  Outcome o;
  o.invariant = "kinetic energy after each impact <= before x (1 + 1e-6)";
  double worst = -1.0;
  long left = 0;
  for (int k = 0; k < impacts; ++k) {
    const double angle = (1.0 + 29.0 * k / std::max(1, impacts - 1)) * std::numbers::pi / 180.0;
    const Vec3 spin{rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20)};
    ParticleStore p;
    // Against the floor: moving along x, down at `angle`. Against the cylinder: at (R - 0.55, 0, 0), moving
    // along y and out along x at `angle`.
    if (floor) p.add({0, 0, 0.55}, {v * std::cos(angle), 0, -v * std::sin(angle)}, 1.0, Family::mobile, 0);
    else p.add({R - 0.55, 0, 0}, {v * std::sin(angle), v * std::cos(angle), 0}, 1.0, Family::mobile, 0);
    p.w[0] = spin;
    Simulation sim(std::move(p), sp);
    const double e0 = kinetic(sim.particles());
    bool touched = false, gone = false;
    long n = 0;
    const auto stop = stop_of([&] {
      for (; n < steps && !gone; n += 10) {
        sim.run(10);
        const Vec3& x = sim.particles().x[0];
        const double gap = floor ? x.z - 0.5 : R - 0.5 - std::hypot(x.x, x.y);
        touched = touched || gap < 0.0;
        gone = touched && gap > 0.01;
      }
    });
    o.steps += sim.step();
    if (stop) {
      o.stopped = true;
      o.diagnosis = *stop;
      break;
    }
    if (!gone) continue;
    ++left;
    worst = std::max(worst, kinetic(sim.particles()) / e0 - 1.0);
  }
  o.worst = worst;
  o.limit = 1e-6;
  o.measured = {{"impacts", static_cast<double>(impacts)}, {"impacts completed", static_cast<double>(left)},
                {"largest energy change after / before - 1", worst}};
  o.kept = !o.stopped && left == impacts && worst <= o.limit;
  return o;
}

}  // namespace

Scenario grazing_impacts_scenario() {
  return {"grazing_impacts", "spinning grains meeting a wall at 1 to 30 degrees; the case's steps bound each impact",
          {{"wall", true, 0.0, "cylinder", "\"cylinder\" or \"floor\"", {"cylinder", "floor"}},
           {"impacts", false, 30, "", "impacts, at angles spread evenly over 1..30 degrees"},
           {"speed", false, 1.0, "", "impact speed, d/tau"},
           {"gamma_n", false, 50.0, "", "normal damping, sqrt(g/d)"},
           {"mu", false, 0.5, "", "wall friction"},
           {"seed", false, 2, "", "random seed of the spins"}},
          &grazing};
}

}  // namespace dem::hard
