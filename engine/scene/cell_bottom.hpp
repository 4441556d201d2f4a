// The cell's rough bottom as its config names it (geometry.bottom): rings or a random layer, frozen
// grains with their tops at h = 0, rotating inside R_s and at rest outside.
#pragma once

#include <cstdint>

#include "core/rng.hpp"
#include "particles/particle_store.hpp"
#include "scene/cell_config.hpp"
#include "scene/random_bottom.hpp"

namespace dem::scene {

// Appends the bottom (ids from 0) to an empty store and returns how many grains it has; for "random"
// fills `report` if given.
std::size_t add_cell_bottom(ParticleStore& p, const CellConfig& c, Rng& rng, RandomBottomReport* report = nullptr);

}  // namespace dem::scene
