// What moves a grain: Newton's equations (mobile) or a prescribed motion (frozen bottom grains).
#pragma once

#include <cstdint>

namespace dem {

enum class Family : std::uint8_t {
  mobile = 0,           // integrated with velocity Verlet
  frozen_rotating = 1,  // rigid rotation about the cell axis at Omega (the inner disk, r < R_s)
  frozen_static = 2,    // at rest (the outer ring, r > R_s)
};

constexpr bool is_frozen(Family f) { return f != Family::mobile; }

}  // namespace dem
