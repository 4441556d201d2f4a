// Helpers the hard-case scenarios share: small cells, running with the worst overlap and lowest grain
// watched every step, and catching a stop's diagnosis.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "hard/hard_case.hpp"
#include "scene/cell_config.hpp"
#include "scene/insertion.hpp"
#include "sim/simulation.hpp"

namespace dem::hard {

// The message of the StabilityError or InputError `f` throws, or nullopt if it returns.
std::optional<std::string> stop_of(const std::function<void()>& f);

// The paper's model in a small cell: split_radius, fill_height (d) and omega from the params where they
// are declared, the rest the defaults (scene/cell_config.hpp).
scene::CellConfig small_cell(const Params& params);

// What a run did, watched at every step.
struct Watch {
  double max_overlap = 0.0;           // delta / d, over contacts and steps
  double worst_r = 0.0, worst_z = 0.0;  // where that contact's first grain was
  double lowest = 1e300;              // lowest mobile centre z
  double max_speed = 0.0;             // d / tau
  double max_radius = 0.0;            // largest r of a mobile centre
  bool finite = true;                 // every position, velocity and spin finite at every check
  long steps = 0;                     // steps completed
  std::optional<std::string> stop;    // the diagnosis, if the run stopped
};

// A gas to pour: the grains scene::insert_grains places for `ins` (seeded with `seed`), in a cylinder of
// radius ins.container_radius with a floor at z = 0, the paper's law at time step dt.
struct PouredGas {
  ParticleStore grains;
  SimulationParams params;
};
PouredGas poured_gas(const scene::InsertionParams& ins, std::uint64_t seed, double dt);

// Runs `steps`, watching every step (an observer: the run's bits are those of an unwatched run); a stop
// (StabilityError) ends the run and is recorded in Watch::stop.
Watch run_watched(Simulation& sim, long steps);
// Whether every position, velocity and spin of every grain is finite.
bool all_finite(const ParticleStore& p);
// "a; b" joined.
std::string join(const std::string& a, const std::string& b);

}  // namespace dem::hard
