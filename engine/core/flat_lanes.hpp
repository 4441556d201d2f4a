// A Vec3 array read as its doubles: kLanes consecutive Vec3s are 3 kLanes consecutive doubles, three
// Lanes (parts 0, 1, 2), so a loop that does the same to every component of every grain runs a part
// at a time with plain vector loads and stores, no transposes. A number per grain (an inverse mass)
// multiplies its own grain's three components: spread_to_part puts it in their lanes; a sum over a
// grain's components needs them in lanes by grain again: by_component. for_each_part runs a loop's
// body for the three parts.
#pragma once

#include <cstddef>
#include <cstring>
#include <type_traits>

#include "core/lanes.hpp"
#include "core/vec3.hpp"

namespace dem {

static_assert(sizeof(Vec3) == 3 * sizeof(double) && std::is_standard_layout_v<Vec3>, "a Vec3 array is its doubles");

// The array's doubles: 3 n of them, without padding (the assertion above), read through the cast as
// GCC's vector loads read memory (memcpy); an empty array's null stays null.
[[gnu::always_inline]] inline double* components_of(Vec3* a) { return reinterpret_cast<double*>(a); }
[[gnu::always_inline]] inline const double* components_of(const Vec3* a) { return reinterpret_cast<const double*>(a); }

inline namespace SHEAR3D_LANES_NAMESPACE {  // bodies and return types depend on kLanes (core/lanes.hpp)

// Where part `part` of the block of grains starting at grain i begins among the doubles.
[[gnu::always_inline]] inline std::size_t part_at(std::size_t i, int part) {
  return 3 * i + static_cast<std::size_t>(part * kLanes);
}

// f(part) for the three parts of kLanes grains' components, part an integral constant.
template <class F>
[[gnu::always_inline]] inline void for_each_part(F f) {
  f(std::integral_constant<int, 0>{});
  f(std::integral_constant<int, 1>{});
  f(std::integral_constant<int, 2>{});
}

[[gnu::always_inline]] inline Lanes load_lanes(const double* at) {
  Lanes v;
  std::memcpy(&v, at, sizeof v);
  return v;
}
[[gnu::always_inline]] inline void store_lanes(double* at, Lanes v) { std::memcpy(at, &v, sizeof v); }

// Lane k of part Part of kLanes grains' components belongs to grain (Part kLanes + k) / 3: that
// grain's lane of s, in every lane of the part.
template <int Part>
[[gnu::always_inline]] inline Lanes spread_to_part(Lanes s) {
  static_assert(Part >= 0 && Part < 3);
#if defined(__AVX512F__)
  static_assert(kLanes == 8);
  if constexpr (Part == 0) return __builtin_shufflevector(s, s, 0, 0, 0, 1, 1, 1, 2, 2);
  else if constexpr (Part == 1) return __builtin_shufflevector(s, s, 2, 3, 3, 3, 4, 4, 4, 5);
  else return __builtin_shufflevector(s, s, 5, 5, 6, 6, 6, 7, 7, 7);
#elif defined(__AVX2__)
  static_assert(kLanes == 4);
  if constexpr (Part == 0) return __builtin_shufflevector(s, s, 0, 0, 0, 1);
  else if constexpr (Part == 1) return __builtin_shufflevector(s, s, 1, 1, 2, 2);
  else return __builtin_shufflevector(s, s, 2, 3, 3, 3);
#else
  static_assert(kLanes == 2);
  if constexpr (Part == 0) return __builtin_shufflevector(s, s, 0, 0);
  else if constexpr (Part == 1) return __builtin_shufflevector(s, s, 0, 1);
  else return __builtin_shufflevector(s, s, 1, 1);
#endif
}

// The three parts of kLanes grains' components as component c of grain k in lane k of out[c].
[[gnu::always_inline]] inline void by_component(const Lanes part[3], Lanes out[3]) {
#if defined(__AVX512F__)
  const Lanes x = __builtin_shufflevector(part[0], part[1], 0, 3, 6, 9, 12, 15, 0, 0);
  const Lanes y = __builtin_shufflevector(part[0], part[1], 1, 4, 7, 10, 13, 0, 0, 0);
  const Lanes z = __builtin_shufflevector(part[0], part[1], 2, 5, 8, 11, 14, 0, 0, 0);
  out[0] = __builtin_shufflevector(x, part[2], 0, 1, 2, 3, 4, 5, 10, 13);
  out[1] = __builtin_shufflevector(y, part[2], 0, 1, 2, 3, 4, 8, 11, 14);
  out[2] = __builtin_shufflevector(z, part[2], 0, 1, 2, 3, 4, 9, 12, 15);
#elif defined(__AVX2__)
  const Lanes x = __builtin_shufflevector(part[0], part[1], 0, 3, 6, 0);
  const Lanes y = __builtin_shufflevector(part[0], part[1], 1, 4, 7, 0);
  const Lanes z = __builtin_shufflevector(part[0], part[1], 2, 5, 0, 0);
  out[0] = __builtin_shufflevector(x, part[2], 0, 1, 2, 5);
  out[1] = __builtin_shufflevector(y, part[2], 0, 1, 2, 6);
  out[2] = __builtin_shufflevector(z, part[2], 0, 1, 4, 7);
#else
  out[0] = __builtin_shufflevector(part[0], part[1], 0, 3);
  out[1] = __builtin_shufflevector(part[0], part[2], 1, 2);
  out[2] = __builtin_shufflevector(part[1], part[2], 0, 3);
#endif
}

}  // namespace SHEAR3D_LANES_NAMESPACE
}  // namespace dem
