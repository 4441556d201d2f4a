// Preparing a pack: settle under gravity, trim to a fill height, and report what was obtained.
#pragma once

#include <limits>

#include "particles/particle_store.hpp"
#include "scene/packing_stats.hpp"
#include "sim/simulation.hpp"

namespace dem::scene {

struct SettleParams {
  double ke_threshold = 1.0e-4;  // kinetic energy per mobile grain at which the pack counts as settled, m g d
  double min_time = 2.0;         // tau; never stop before (grains are still falling at first)
  double max_time = 200.0;       // tau; not settled by then is an error
  double check_interval = 0.5;   // tau between kinetic-energy checks
};

struct SettleReport {
  double time = 0.0;             // tau spent settling
  double ke_per_grain = 0.0;     // at the end
  // Cost of building and settling, where it was measured (the pack command; NaN otherwise): a run cut
  // from a pack carries its pack's cost, so a study can charge it.
  double wall_s = std::numeric_limits<double>::quiet_NaN();
  double cpu_s = std::numeric_limits<double>::quiet_NaN();
};

// Runs `sim` (drive off) until the kinetic energy per mobile grain falls below the threshold.
// Throws InputError if it does not within max_time.
SettleReport settle(Simulation& sim, const SettleParams& params, Observer* progress = nullptr);

// Keeps the frozen grains and the mobile grains whose centre lies at z <= height.
ParticleStore trim_to_height(const ParticleStore& p, double height);


// Heights are measured from z = z_bottom (the top of the bottom layer).
PackingStats packing_stats(const ParticleStore& p, double container_radius, double z_bottom);

}  // namespace dem::scene
