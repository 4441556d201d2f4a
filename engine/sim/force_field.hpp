// Computes all forces and torques of one step. The concrete type is a ContactLaw composition chosen
// once from the scene (force_registry.cpp); the step loop pays one virtual call per step.
#pragma once

#include <memory>
#include <string>

#include "contact/contact_energy.hpp"
#include "contact/contact_params.hpp"
#include "core/vec3.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_store.hpp"
#include "sim/contact_stats.hpp"
#include "walls/wall_set.hpp"

namespace dem {

class ForceField {
 public:
  virtual ~ForceField() = default;
  // Overwrites p.f and p.t with this step's forces and torques; updates contact histories. With an
  // energy tally (reset by the caller) the contacts' energy flows are added to it: the one-contact
  // path then runs instead of the batched one, with the same forces bit for bit.
  virtual void compute(ParticleStore& p, NeighborList& nl, double dt, ContactStats& stats,
                       contact::ContactEnergy* energy = nullptr) const = 0;
  virtual bool has_history() const = 0;
  // The active effects, e.g. "gravity, hertz normal, viscous damping, coulomb friction, cylinder wall".
  virtual std::string describe() const = 0;
};

// Picks the composition the scene calls for: normal law by name, damping only if gamma_n > 0,
// tangential history only with friction (mu > 0 and k_t > 0), its damping only if gamma_t > 0.
std::unique_ptr<ForceField> make_force_field(const contact::ContactParams& params, const walls::WallSet& walls,
                                             const Vec3& gravity);

// Contacts per batch in the force loop as built (core/lanes.hpp: 8 with AVX-512, 4 with AVX2, 2 with SSE2),
// for benchmark records: the code calling it may be built for another instruction set than the physics.
int contact_batch_lanes();

}  // namespace dem
