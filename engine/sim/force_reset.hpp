// The start of a step's forces: gravity on the grains from n_frozen on (mobile ones and ghosts), zero
// on the frozen ones and every torque zero. The weighed range a part at a time (core/flat_lanes.hpp):
// part c's lane k is component (c kLanes + k) mod 3 of grain i + (c kLanes + k) / 3, so mass[i] * g
// with the one-grain form's multiplies, the same bits.
#pragma once

#include <algorithm>
#include <cstddef>

#include "core/flat_lanes.hpp"
#include "particles/particle_store.hpp"

namespace dem {
inline namespace SHEAR3D_LANES_NAMESPACE {  // its body depends on kLanes (core/lanes.hpp)

inline void reset_forces(ParticleStore& p, const Vec3& gravity, bool weighed) {
  const std::size_t n = p.size(), n_frozen = std::min(p.n_frozen, n);
  std::fill(p.t.begin(), p.t.begin() + static_cast<std::ptrdiff_t>(n), Vec3{});
  if (!weighed) {
    std::fill(p.f.begin(), p.f.begin() + static_cast<std::ptrdiff_t>(n), Vec3{});
    return;
  }
  std::fill(p.f.begin(), p.f.begin() + static_cast<std::ptrdiff_t>(n_frozen), Vec3{});
  const double g[3] = {gravity.x, gravity.y, gravity.z};
  Lanes g_part[3];
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < kLanes; ++k) g_part[c][k] = g[(c * kLanes + k) % 3];
  double* __restrict f = components_of(p.f.data());
  std::size_t i = n_frozen;
  for (; i + kLanes <= n; i += kLanes) {
    const Lanes m = load_lanes(&p.mass[i]);
    for_each_part([&](auto part) __attribute__((always_inline)) {
      store_lanes(f + part_at(i, part.value), spread_to_part<part.value>(m) * g_part[part.value]);
    });
  }
  for (; i < n; ++i) p.f[i] = p.mass[i] * gravity;
}

}  // namespace SHEAR3D_LANES_NAMESPACE
}  // namespace dem
