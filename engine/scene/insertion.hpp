// Seeded, deterministic insertion of non-overlapping mobile grains into the cylinder: sites of a
// cubic lattice of spacing a >= 1.1 d_max, each jittered by at most (a - d_max)/2 so no two grains
// overlap, filled layer by layer from z_min up until `count` grains are placed.
#pragma once

#include <cstdint>

#include "core/rng.hpp"
#include "particles/particle_store.hpp"

namespace dem::scene {

struct InsertionParams {
  double container_radius;     // grains stay within container_radius - d_max / 2 - gap
  double z_min;                // lowest centre height
  std::size_t count;           // grains to insert
  double diameter = 1.0;       // mean diameter
  double polydispersity = 0.0; // diameters uniform in [d (1 - p), d (1 + p)]
  double spacing_factor = 1.1; // lattice spacing / d_max
  double speed = 0.0;          // random initial velocity components in [-speed, speed]
};

// Appends the grains (ids from first_id on); returns the height of the highest centre placed.
double insert_grains(ParticleStore& p, const InsertionParams& params, Rng& rng, std::uint32_t first_id);

// Grains per horizontal lattice layer (to size an insertion for a target height).
std::size_t lattice_sites_per_layer(const InsertionParams& params);

}  // namespace dem::scene
