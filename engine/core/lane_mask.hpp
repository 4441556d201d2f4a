// What pass 1 does with a batch's comparison: a LaneMask as bits (bit j for lane j), the indices of
// the true lanes packed in order, and the bits spread to one byte per lane. One instruction or a table
// lookup each with AVX-512 or AVX2, where a lane-by-lane loop takes several per lane.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include "core/lanes.hpp"

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

namespace dem {
inline namespace SHEAR3D_LANES_NAMESPACE {  // core/lanes.hpp

// Bit j set where lane j of m is true.
[[gnu::always_inline]] inline unsigned mask_bits(LaneMask m) {
#if defined(__AVX512F__)
  const __m512i v = reinterpret_cast<__m512i>(m);
  return _mm512_test_epi64_mask(v, v);
#elif defined(__AVX2__)
  return static_cast<unsigned>(_mm256_movemask_pd(reinterpret_cast<__m256d>(m)));
#else
  unsigned bits = 0;
  for (int j = 0; j < kLanes; ++j) bits |= (m[j] != 0 ? 1u : 0u) << j;
  return bits;
#endif
}

// Whether every lane of m is true.
[[gnu::always_inline]] inline bool all_lanes(LaneMask m) { return mask_bits(m) == (1u << kLanes) - 1u; }

namespace detail {
// For each mask of kLanes bits: the set bits' positions in order (AVX2's packing), and one byte per bit.
struct MaskTables {
  std::array<std::array<std::uint8_t, 8>, 1u << kLanes> positions{};
  std::array<std::uint64_t, 1u << kLanes> bytes{};
};
constexpr MaskTables make_mask_tables() {
  MaskTables t;
  for (unsigned bits = 0; bits < (1u << kLanes); ++bits) {
    int n = 0;
    for (int j = 0; j < kLanes; ++j)
      if (bits & (1u << j)) {
        t.positions[bits][n++] = static_cast<std::uint8_t>(j);
        t.bytes[bits] |= std::uint64_t{1} << (8 * j);
      }
  }
  return t;
}
inline constexpr MaskTables kMaskTables = make_mask_tables();
}  // namespace detail

// Writes first + j for each set bit j of `bits`, in increasing j, to out[0], out[1], ...; returns how
// many. May write up to kLanes values in all, so `out` needs room for kLanes.
[[gnu::always_inline]] inline unsigned pack_set_lanes(unsigned bits, std::uint32_t first, std::uint32_t* out) {
#if defined(__AVX512F__)
  const __m256i index = _mm256_add_epi32(_mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), _mm256_set1_epi32(static_cast<int>(first)));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(static_cast<__mmask8>(bits), index));
#elif defined(__AVX2__)
  std::uint32_t positions;
  std::memcpy(&positions, detail::kMaskTables.positions[bits].data(), sizeof positions);
  const __m128i index = _mm_add_epi32(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(static_cast<int>(positions))),
                                      _mm_set1_epi32(static_cast<int>(first)));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), index);
#else
  for (int j = 0; j < kLanes; ++j) out[j] = first + detail::kMaskTables.positions[bits][j];
#endif
  return static_cast<unsigned>(__builtin_popcount(bits));
}

// Writes values[j] for each set bit j of `bits`, in increasing j, to out[0], out[1], ...; returns how
// many. Reads kLanes values and may write up to kLanes.
[[gnu::always_inline]] inline unsigned pack_set_values(unsigned bits, const std::uint32_t* values, std::uint32_t* out) {
#if defined(__AVX512F__)
  const __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(values));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_maskz_compress_epi32(static_cast<__mmask8>(bits), v));
#elif defined(__AVX2__)
  std::uint32_t positions;
  std::memcpy(&positions, detail::kMaskTables.positions[bits].data(), sizeof positions);
  const __m128i order = _mm_cvtepu8_epi32(_mm_cvtsi32_si128(static_cast<int>(positions)));
  const __m128 v = _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(values)));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), _mm_castps_si128(_mm_permutevar_ps(v, order)));
#else
  for (int j = 0; j < kLanes; ++j) out[j] = values[detail::kMaskTables.positions[bits][j]];
#endif
  return static_cast<unsigned>(__builtin_popcount(bits));
}

// Byte j is 1 where bit j of `bits` is set, 0 elsewhere (kLanes bytes; the rest are 0).
[[gnu::always_inline]] inline std::uint64_t spread_to_bytes(unsigned bits) { return detail::kMaskTables.bytes[bits]; }

}  // namespace SHEAR3D_LANES_NAMESPACE
}  // namespace dem
