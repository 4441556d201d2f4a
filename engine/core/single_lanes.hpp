// Contacts in single precision (contact.precision = "single"): SingleLanes holds one float of each of
// kSingleLanes contacts, twice as many per register as Lanes (16 with AVX-512, 8 with AVX2). The
// contact laws are written for T = double and T = Lanes; SingleLanes lets the same text compile for
// floats: a number (a law's k_n, a literal 0.5) becomes a float in every lane, comparisons give a
// SingleMask for select(). Only the law runs in floats: the caller takes the two centres' difference in
// double and rounds it (so r and the overlap carry float errors of ~1e-7 d, not of the positions' size;
// sim/pair_kernel.hpp), and forces are summed in double.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/lanes.hpp"

namespace dem {

inline constexpr int kSingleLanes = 2 * kLanes;
using FloatVector = float __attribute__((vector_size(4 * kSingleLanes)));
using FloatMask = std::int32_t __attribute__((vector_size(4 * kSingleLanes)));

struct SingleMask {
  FloatMask m;
};

struct SingleLanes {
  FloatVector v{};

  SingleLanes() = default;
  constexpr explicit SingleLanes(FloatVector x) : v(x) {}
  // A number in every lane (implicit, as GCC's vectors take a scalar operand).
  SingleLanes(double s) : v(FloatVector{} + static_cast<float>(s)) {}  // NOLINT(google-explicit-constructor)

  float operator[](int j) const { return v[j]; }
  SingleLanes& operator+=(SingleLanes o) { v += o.v; return *this; }
  SingleLanes& operator-=(SingleLanes o) { v -= o.v; return *this; }
  SingleLanes& operator*=(SingleLanes o) { v *= o.v; return *this; }
  SingleLanes& operator/=(SingleLanes o) { v /= o.v; return *this; }
  friend SingleLanes operator+(SingleLanes a, SingleLanes b) { return SingleLanes(a.v + b.v); }
  friend SingleLanes operator-(SingleLanes a, SingleLanes b) { return SingleLanes(a.v - b.v); }
  friend SingleLanes operator*(SingleLanes a, SingleLanes b) { return SingleLanes(a.v * b.v); }
  friend SingleLanes operator/(SingleLanes a, SingleLanes b) { return SingleLanes(a.v / b.v); }
  friend SingleLanes operator-(SingleLanes a) { return SingleLanes(-a.v); }
  friend SingleMask operator>(SingleLanes a, SingleLanes b) { return {a.v > b.v}; }
  friend SingleMask operator<(SingleLanes a, SingleLanes b) { return {a.v < b.v}; }
};

// Two Lanes of doubles rounded to floats (as static_cast<float> rounds) and joined: lo in lanes
// [0, kLanes), hi in [kLanes, 2 kLanes).
[[gnu::always_inline]] inline SingleLanes rounded(Lanes lo, Lanes hi) {
  using Half = float __attribute__((vector_size(4 * kLanes)));
  const Half a = __builtin_convertvector(lo, Half), b = __builtin_convertvector(hi, Half);
  SingleLanes r;
  std::memcpy(&r.v, &a, sizeof a);
  std::memcpy(reinterpret_cast<char*>(&r.v) + sizeof a, &b, sizeof b);
  return r;
}

[[gnu::always_inline]] inline SingleLanes sqrt_of(SingleLanes x) {
  SingleLanes r;  // lane by lane: packed square roots with -fno-math-errno
  for (int j = 0; j < kSingleLanes; ++j) r.v[j] = std::sqrt(x.v[j]);
  return r;
}
[[gnu::always_inline]] inline SingleLanes abs_of(SingleLanes x) {
  const FloatMask magnitude = ~(FloatMask{} + INT32_MIN);
  return SingleLanes(reinterpret_cast<FloatVector>(reinterpret_cast<FloatMask>(x.v) & magnitude));
}
[[gnu::always_inline]] inline SingleLanes select(SingleMask take_a, SingleLanes a, SingleLanes b) {
  return SingleLanes(take_a.m ? a.v : b.v);
}

}  // namespace dem
