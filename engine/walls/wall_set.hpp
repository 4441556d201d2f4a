// The walls a scene names. Each present wall owns one tangential-history column in ParticleStore
// (ParticleStore::wall_shear[slot]) so its history moves with the grains when they are reordered.
#pragma once

#include <optional>

#include "walls/cylinder_wall.hpp"
#include "walls/plane_wall.hpp"

namespace dem::walls {

struct WallSet {
  std::optional<CylinderWall> cylinder;
  std::optional<PlaneWall> floor;

  static constexpr int cylinder_slot = 0;
  static constexpr int floor_slot = 1;
  static constexpr int slots = 2;
  bool empty() const { return !cylinder && !floor; }
};

}  // namespace dem::walls
