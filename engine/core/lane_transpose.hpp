// Lanes from records of four doubles (one record per contact, in lane order): component c of record j
// becomes lane j of the c-th Lanes. Each record is one vector load, and a transpose in registers puts
// the components in lanes, where loading each double on its own costs a load and a shuffle per double.
// Moves only: the bits are those of the records.
#pragma once

#include <cstring>

#include "core/lanes.hpp"

namespace dem {

using Quad = double __attribute__((vector_size(32)));  // one record: four doubles

// The four doubles from `at` as one record (one unaligned vector load).
[[gnu::always_inline]] inline Quad load_quad(const void* at) {
  Quad q;
  std::memcpy(&q, at, sizeof q);
  return q;
}

namespace detail {
// The 4x4 transpose of each 256-bit part of four Lanes (the unpack-and-permute one: pairs within
// 128-bit halves, then halves across). With AVX-512 a Lanes holds two parts.
[[gnu::always_inline]] inline void transpose_parts(const Lanes r[4], Lanes out[4]) {
#if defined(__AVX512F__)
  static_assert(kLanes == 8);
  const Lanes t0 = __builtin_shufflevector(r[0], r[1], 0, 8, 2, 10, 4, 12, 6, 14);
  const Lanes t1 = __builtin_shufflevector(r[0], r[1], 1, 9, 3, 11, 5, 13, 7, 15);
  const Lanes t2 = __builtin_shufflevector(r[2], r[3], 0, 8, 2, 10, 4, 12, 6, 14);
  const Lanes t3 = __builtin_shufflevector(r[2], r[3], 1, 9, 3, 11, 5, 13, 7, 15);
  out[0] = __builtin_shufflevector(t0, t2, 0, 1, 8, 9, 4, 5, 12, 13);
  out[1] = __builtin_shufflevector(t1, t3, 0, 1, 8, 9, 4, 5, 12, 13);
  out[2] = __builtin_shufflevector(t0, t2, 2, 3, 10, 11, 6, 7, 14, 15);
  out[3] = __builtin_shufflevector(t1, t3, 2, 3, 10, 11, 6, 7, 14, 15);
#elif defined(__AVX2__)
  static_assert(kLanes == 4);
  const Lanes t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6);  // r0.0 r1.0 r0.2 r1.2
  const Lanes t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);  // r0.1 r1.1 r0.3 r1.3
  const Lanes t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6);
  const Lanes t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
  out[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  out[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  out[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  out[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
#else
  (void)r, (void)out;  // SSE2 builds move records lane by lane (below)
#endif
}
}  // namespace detail

// out[c][j] = record(j)[c] for j < kLanes and c < 4, where record(j) gives a Quad.
template <class Record>
[[gnu::always_inline]] inline void transpose_records(Record record, Lanes out[4]) {
#if defined(__AVX512F__)
  const Lanes r[4] = {  // records j and j + 4 in one register
      __builtin_shufflevector(record(0), record(4), 0, 1, 2, 3, 4, 5, 6, 7),
      __builtin_shufflevector(record(1), record(5), 0, 1, 2, 3, 4, 5, 6, 7),
      __builtin_shufflevector(record(2), record(6), 0, 1, 2, 3, 4, 5, 6, 7),
      __builtin_shufflevector(record(3), record(7), 0, 1, 2, 3, 4, 5, 6, 7)};
  detail::transpose_parts(r, out);
#elif defined(__AVX2__)
  const Lanes r[4] = {record(0), record(1), record(2), record(3)};
  detail::transpose_parts(r, out);
#else
  for (int j = 0; j < kLanes; ++j) {
    const Quad q = record(j);
    for (int c = 0; c < 4; ++c) out[c][j] = q[c];
  }
#endif
}

}  // namespace dem
