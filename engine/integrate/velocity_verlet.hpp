// Velocity Verlet for translation and rotation of the mobile grains (spheres: no orientation needed).
//   v(t+dt/2) = v(t) + F(t)/m dt/2,  x(t+dt) = x(t) + v(t+dt/2) dt      (kick_drift)
//   v(t+dt)   = v(t+dt/2) + F(t+dt)/m dt/2                             (kick)
// and the same for omega with torque / inertia. As in LAMMPS's granular integrators, contact forces
// are evaluated with the half-step velocities.
#pragma once

#include <cstddef>

#include "particles/particle_store.hpp"

namespace dem::integrate {

void kick_drift(ParticleStore& p, double dt);

// Returns the largest squared speed among mobile grains and its index; a NaN or Inf speed or spin
// is returned as +Inf so that any finite limit rejects it.
struct SpeedReport {
  double max_v2 = 0.0;
  std::size_t index = 0;
};
SpeedReport kick(ParticleStore& p, double dt);

}  // namespace dem::integrate
