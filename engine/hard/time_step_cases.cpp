// The time step at and beyond the stability edge. A gas of grains poured into a cylinder (impacts at a
// few d/tau, the fastest contacts of a settling pack) is run for trial_time at each dt of a geometric
// bisection between dt_low (stable) and dt_high (not), which brackets the largest stable dt. Just beyond
// the edge the guard must stop the run while the state is still finite (so nothing non-finite can reach
// an output), and the dt it suggests must run stable when tried.
#include <cmath>
#include <string>

#include "core/rng.hpp"
#include "hard/scenarios.hpp"
#include "hard/scene_tools.hpp"
#include "scene/insertion.hpp"

namespace dem::hard {

namespace {

struct Trial {
  bool stable = false;
  bool finite_at_stop = true;
  std::string stop;
  long steps = 0;
};

Trial trial(const Params& params, double dt) {
  scene::InsertionParams ins;
  ins.container_radius = params.number("radius");
  ins.z_min = 0.6;
  ins.count = static_cast<std::size_t>(params.number("grains"));
  ins.speed = params.number("speed");
  PouredGas gas = poured_gas(ins, static_cast<std::uint64_t>(params.number("seed")), dt);
  Trial t;
  std::optional<Simulation> sim;
  const auto stop = stop_of([&] {
    sim.emplace(std::move(gas.grains), gas.params);
    sim->run(std::lround(params.number("trial_time") / dt));
  });
  t.stable = !stop;
  t.stop = stop.value_or("");
  if (sim) t.steps = sim->step(), t.finite_at_stop = all_finite(sim->particles());
  return t;
}

// The number after "try dt <= " in a diagnosis, or NaN.
double suggested_dt(const std::string& msg) {
  const auto at = msg.find("try dt <= ");
  return at == std::string::npos ? NAN : std::strtod(msg.c_str() + at + 10, nullptr);
}

Outcome edge(const Params& params, long iterations) {
  Outcome o;
  o.invariant = "dt_low stable, dt_high not; just beyond the edge the guard stops with a finite state and a dt "
                "suggestion that runs stable";
  double lo = params.number("dt_low"), hi = params.number("dt_high");
  const Trial at_lo = trial(params, lo), at_hi = trial(params, hi);
  o.steps = at_lo.steps + at_hi.steps;
  Trial beyond = at_hi;
  for (long k = 0; k < iterations && at_lo.stable && !at_hi.stable; ++k) {
    const double mid = std::sqrt(lo * hi);
    const Trial t = trial(params, mid);
    o.steps += t.steps;
    if (t.stable) lo = mid;
    else hi = mid, beyond = t;
  }
  const double suggestion = suggested_dt(beyond.stop);
  const Trial retry = std::isfinite(suggestion) ? trial(params, suggestion) : Trial{};
  o.steps += retry.steps;
  o.worst = lo;
  o.limit = hi;
  o.stopped = false;
  o.diagnosis = beyond.stop;
  o.measured = {{"largest stable dt found (tau)", lo},
                {"smallest unstable dt found (tau)", hi},
                {"dt the guard suggested (tau)", suggestion},
                {"suggested dt ran stable", retry.stable ? 1.0 : 0.0},
                {"state finite at the stop", beyond.finite_at_stop ? 1.0 : 0.0}};
  o.kept = at_lo.stable && !at_hi.stable && !beyond.stable && beyond.finite_at_stop && retry.stable;
  return o;
}

}  // namespace

Scenario time_step_edge_scenario() {
  return {"time_step_edge",
          "bisection for the largest stable dt of a poured gas; the case's steps are bisection iterations",
          {{"grains", false, 200, "", "grains"},
           {"radius", false, 3.0, "", "cylinder radius, d"},
           {"speed", false, 2.0, "", "initial velocity components in [-speed, speed], d/tau"},
           {"trial_time", false, 3.0, "", "tau each trial dt runs"},
           {"dt_low", false, 1e-4, "", "lower bracket, must be stable"},
           {"dt_high", false, 2e-2, "", "upper bracket, must not be"},
           {"seed", false, 3, "", "random seed"}},
          &edge};
}

}  // namespace dem::hard
