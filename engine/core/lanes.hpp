// Several contacts at once: Lanes holds one double of each of kLanes contacts in a GCC vector, so one
// instruction advances them all (8 in an AVX-512 register, 4 in an AVX2 one, 2 in the SSE2 register
// every x86-64 has; CMake's SHEAR3D_SIMD picks). Arithmetic is lane-wise IEEE +, -, *, /, sqrt, and
// never fused (-ffp-contract=off), so a contact computed in a lane has the same bits as the same
// contact computed with doubles.
//
// The contact laws are written once against these helpers, for T = double and for T = Lanes:
// select() replaces a branch (both sides are evaluated; the unselected one may be Inf or NaN and is
// discarded), sqrt_of() and abs_of() the <cmath> calls.
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace dem {

#if defined(__AVX512F__)
inline constexpr int kLanes = 8;  // one 512-bit register
#define SHEAR3D_LANES_NAMESPACE lanes8
#elif defined(__AVX2__)
inline constexpr int kLanes = 4;  // one 256-bit register
#define SHEAR3D_LANES_NAMESPACE lanes4
#else
inline constexpr int kLanes = 2;  // one SSE2 register
#define SHEAR3D_LANES_NAMESPACE lanes2
#endif
// Code whose names do not show the width (no Lanes in its signature) but whose body depends on it is
// declared in `inline namespace SHEAR3D_LANES_NAMESPACE`, so that a binary built from objects of two
// widths (the tests at narrower instruction sets link this build's library) holds one definition of
// each per width, not two bodies under one name.
using Lanes = double __attribute__((vector_size(8 * kLanes)));
using LaneMask = std::int64_t __attribute__((vector_size(8 * kLanes)));  // all bits set where true

inline double sqrt_of(double x) { return std::sqrt(x); }
inline double abs_of(double x) { return std::fabs(x); }
template <class T>
inline T select(bool take_a, const T& a, const T& b) { return take_a ? a : b; }

[[gnu::always_inline]] inline Lanes sqrt_of(Lanes x) {
  // Lane by lane: with -fno-math-errno (set for the physics library) GCC emits packed square roots.
  Lanes r;
  for (int j = 0; j < kLanes; ++j) r[j] = std::sqrt(x[j]);
  return r;
}
[[gnu::always_inline]] inline Lanes abs_of(Lanes x) {
  const LaneMask magnitude = ~(LaneMask{} + INT64_MIN);  // clear the sign bit, as fabs does
  return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(x) & magnitude);
}
[[gnu::always_inline]] inline Lanes select(LaneMask take_a, const Lanes& a, const Lanes& b) {
  return take_a ? a : b;
}
[[gnu::always_inline]] inline Lanes broadcast(double v) { return Lanes{} + v; }
// v as a T: the number itself, or v in every lane.
template <class T>
[[gnu::always_inline]] inline T constant(double v) {
  if constexpr (std::is_same_v<T, double>) return v;
  else if constexpr (std::is_same_v<T, Lanes>) return broadcast(v);
  else return T(v);  // a lane class that broadcasts a number (core/single_lanes.hpp)
}

}  // namespace dem
