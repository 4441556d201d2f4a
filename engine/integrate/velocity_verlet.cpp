#include "integrate/velocity_verlet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/flat_lanes.hpp"
#include "core/lane_mask.hpp"

namespace dem::integrate {
namespace {

// Every component of a kicked velocity or spin below it in magnitude: its square and the sum of three
// are finite (3e300 < DBL_MAX), so a block within it needs no per-grain finiteness check.
constexpr double kSafeComponent = 1e150;

// Part `Part` of a block's velocities (or spins) a after a half kick: a + (half / m) f, the one-grain
// form's operations, `scale` holding half / m (half / I) grain by grain.
template <int Part>
[[gnu::always_inline]] inline Lanes kicked(const double* a, const double* force, Lanes scale, std::size_t i) {
  return load_lanes(a + part_at(i, Part)) + spread_to_part<Part>(scale) * load_lanes(force + part_at(i, Part));
}

}  // namespace

// The mobile grains kLanes at a time as flat doubles (core/flat_lanes.hpp), the rest one by one: each
// component with the operations of the one-grain form below, so the same bits.
void kick_drift(ParticleStore& p, double dt) {
  const double half = 0.5 * dt;
  const std::size_t end = p.n_local();
  std::size_t i = p.n_frozen;
  double* __restrict x = components_of(p.x.data());
  double* __restrict v = components_of(p.v.data());
  double* __restrict w = components_of(p.w.data());
  const double* __restrict f = components_of(p.f.data());
  const double* __restrict t = components_of(p.t.data());
  for (; i + kLanes <= end; i += kLanes) {
    const Lanes kick_v = half * load_lanes(&p.inv_mass[i]);  // half * inv_mass[i], grain by grain
    const Lanes kick_w = half * load_lanes(&p.inv_inertia[i]);
    for_each_part([&](auto part) __attribute__((always_inline)) {
      const std::size_t at = part_at(i, part.value);
      const Lanes vk = kicked<part.value>(v, f, kick_v, i);
      store_lanes(v + at, vk);
      store_lanes(w + at, kicked<part.value>(w, t, kick_w, i));
      store_lanes(x + at, load_lanes(x + at) + dt * vk);
    });
  }
  for (; i < end; ++i) {
    p.v[i] += (half * p.inv_mass[i]) * p.f[i];
    p.w[i] += (half * p.inv_inertia[i]) * p.t[i];
    p.x[i] += dt * p.v[i];
  }
}

// Blocks of kLanes grains kicked as in kick_drift while every new component is below kSafeComponent,
// each block's squared speeds taken lane by lane as norm2 takes them; from the first block that is
// not (a NaN, an Inf, a runaway grain) the one-grain form, which stops at the first grain whose speed
// or spin is not finite, as before. The report is the one-grain form's: the first grain of the
// largest squared speed (each lane keeps the first of its own largest, the smallest index among the
// lanes holding the largest wins).
SpeedReport kick(ParticleStore& p, double dt) {
  const double half = 0.5 * dt;
  const std::size_t end = p.n_local();
  std::size_t i = p.n_frozen;
  double* __restrict v = components_of(p.v.data());
  double* __restrict w = components_of(p.w.data());
  const double* __restrict f = components_of(p.f.data());
  const double* __restrict t = components_of(p.t.data());
  const Lanes safe = broadcast(kSafeComponent);
  Lanes lane{};
  for (int j = 0; j < kLanes; ++j) lane[j] = j;
  Lanes best{}, best_at{};  // per lane: the largest squared speed so far and its grain (exact in a double)
  for (; i + kLanes <= end; i += kLanes) {
    const Lanes kick_v = half * load_lanes(&p.inv_mass[i]);
    const Lanes kick_w = half * load_lanes(&p.inv_inertia[i]);
    Lanes vk[3], wk[3];
    LaneMask within = LaneMask{} - 1;  // all true
    for_each_part([&](auto part) __attribute__((always_inline)) {
      vk[part.value] = kicked<part.value>(v, f, kick_v, i);
      wk[part.value] = kicked<part.value>(w, t, kick_w, i);
      within &= (abs_of(vk[part.value]) < safe) & (abs_of(wk[part.value]) < safe);  // false for NaN
    });
    if (!all_lanes(within)) break;
    for_each_part([&](auto part) __attribute__((always_inline)) {
      store_lanes(v + part_at(i, part.value), vk[part.value]);
      store_lanes(w + part_at(i, part.value), wk[part.value]);
    });
    Lanes c[3];
    by_component(vk, c);
    const Lanes v2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];  // norm2's order
    const LaneMask larger = v2 > best;
    best = select(larger, v2, best);
    best_at = select(larger, lane + static_cast<double>(i), best_at);
  }
  SpeedReport r;
  for (int j = 0; j < kLanes; ++j) r.max_v2 = std::max(r.max_v2, best[j]);
  if (r.max_v2 > 0.0) {
    double first = std::numeric_limits<double>::infinity();
    for (int j = 0; j < kLanes; ++j)
      if (best[j] == r.max_v2) first = std::min(first, best_at[j]);
    r.index = static_cast<std::size_t>(first);
  }
  for (; i < end; ++i) {
    p.v[i] += (half * p.inv_mass[i]) * p.f[i];
    p.w[i] += (half * p.inv_inertia[i]) * p.t[i];
    const double v2 = norm2(p.v[i]);
    const double w2 = norm2(p.w[i]);
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!(v2 <= r.max_v2) || !(w2 < inf)) {  // true for NaN too, which must not be lost
      r.index = i;
      if (!std::isfinite(v2) || !std::isfinite(w2)) {
        r.max_v2 = inf;
        break;
      }
      r.max_v2 = v2;
    }
  }
  return r;
}

}  // namespace dem::integrate
