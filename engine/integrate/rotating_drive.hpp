// Prescribed rigid rotation of the frozen_rotating grains about the z axis (the split-bottom's inner
// disk). Positions are recomputed from the reference positions at each step's exact angle
// theta = Omega * (step - start_step) * dt, so they never drift; velocities are Omega z x r and spins
// Omega z, which is what contacts with these grains see.
#pragma once

#include "particles/particle_store.hpp"

namespace dem::integrate {

struct RotatingDrive {
  double omega = 0.0;     // angular velocity, sqrt(g/d)
  long start_step = -1;   // step at which the rotation started; < 0: not started (grains at rest)

  bool running() const { return start_step >= 0; }
  // Places the frozen_rotating grains for step `step`.
  void apply(ParticleStore& p, long step, double dt) const;
};

}  // namespace dem::integrate
