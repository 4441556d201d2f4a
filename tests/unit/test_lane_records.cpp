// The moves the passes in lanes make (core/lane_transpose.hpp, core/lane_mask.hpp,
// core/flat_lanes.hpp), against what they promise lane by lane: records transposed into lanes, masks
// as bits, the true lanes' indices (and given values) packed in order, the bits spread to bytes, a
// number per grain spread over its components and the components taken back by grain (and the force
// reset built on them). Exhaustive over the masks of kLanes lanes; built for each instruction set like
// test_pair_kernel, since each has its own code.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/flat_lanes.hpp"
#include "core/lane_mask.hpp"
#include "core/lane_transpose.hpp"
#include "sim/force_reset.hpp"

namespace dem {
namespace {

TEST(LaneRecords, TransposeTakesComponentCOfRecordJToLaneJ) {
  std::vector<Quad> records(3 * kLanes);
  for (std::size_t r = 0; r < records.size(); ++r)
    for (int c = 0; c < 4; ++c) records[r][c] = 100.0 * static_cast<double>(r) + c + 0.25;
  const int order[8] = {5, 0, 7, 7, 2, 11, 3, 9};  // out of order, one repeated
  Lanes out[4];
  transpose_records([&](int j) -> const Quad& { return records[static_cast<std::size_t>(order[j])]; }, out);
  for (int j = 0; j < kLanes; ++j)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(out[c][j], records[static_cast<std::size_t>(order[j])][c]) << "lane " << j << ", component " << c;
}

TEST(LaneRecords, MasksBecomeBitsPackedIndicesAndBytes) {
  for (unsigned bits = 0; bits < (1u << kLanes); ++bits) {
    LaneMask m{};
    for (int j = 0; j < kLanes; ++j) m[j] = (bits >> j) & 1u ? -1 : 0;
    ASSERT_EQ(mask_bits(m), bits);
    // The comparisons the passes make give such masks.
    Lanes a{}, b{};
    for (int j = 0; j < kLanes; ++j) a[j] = (bits >> j) & 1u ? 1.0 : 2.0, b[j] = 1.5;
    ASSERT_EQ(mask_bits(a < b), bits);

    std::uint32_t out[kLanes + 1];
    for (auto& o : out) o = 0xdeadbeef;
    const unsigned n = pack_set_lanes(bits, 1000, out);
    ASSERT_EQ(n, static_cast<unsigned>(__builtin_popcount(bits)));
    unsigned k = 0;
    for (int j = 0; j < kLanes; ++j) {
      if ((bits >> j) & 1u) {
        ASSERT_EQ(out[k++], 1000u + static_cast<unsigned>(j)) << "mask " << bits;
      }
    }
    ASSERT_EQ(out[kLanes], 0xdeadbeefu) << "wrote past kLanes values";

    std::uint32_t values[kLanes], packed[kLanes + 1];
    for (int j = 0; j < kLanes; ++j) values[j] = 7000u + 13u * static_cast<unsigned>(j);
    for (auto& o : packed) o = 0xdeadbeef;
    ASSERT_EQ(pack_set_values(bits, values, packed), n);
    k = 0;
    for (int j = 0; j < kLanes; ++j) {
      if ((bits >> j) & 1u) {
        ASSERT_EQ(packed[k++], values[j]) << "mask " << bits;
      }
    }
    ASSERT_EQ(packed[kLanes], 0xdeadbeefu) << "wrote past kLanes values";

    const std::uint64_t bytes = spread_to_bytes(bits);
    for (int j = 0; j < 8; ++j) ASSERT_EQ((bytes >> (8 * j)) & 0xffu, j < kLanes ? (bits >> j) & 1u : 0u) << "mask " << bits;
  }
}

TEST(LaneRecords, PartsOfFlatComponentsBelongToTheirGrains) {
  // kLanes grains' Vec3s, component c of grain k = 10 k + c, read as their doubles.
  std::vector<Vec3> grains(kLanes);
  for (int k = 0; k < kLanes; ++k) grains[static_cast<std::size_t>(k)] = {10.0 * k, 10.0 * k + 1, 10.0 * k + 2};
  const double* flat = components_of(grains.data());
  Lanes part[3], per_grain{};
  for (int c = 0; c < 3; ++c) part[c] = load_lanes(flat + c * kLanes);
  for (int k = 0; k < kLanes; ++k) per_grain[k] = 10.0 * k;
  const Lanes spread[3] = {spread_to_part<0>(per_grain), spread_to_part<1>(per_grain), spread_to_part<2>(per_grain)};
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < kLanes; ++k) {
      const int element = c * kLanes + k;  // the flat double this lane holds
      EXPECT_EQ(part[c][k], 10.0 * (element / 3) + element % 3);
      EXPECT_EQ(spread[c][k], 10.0 * (element / 3)) << "part " << c << ", lane " << k << ": its grain's number";
    }
  Lanes by[3];
  by_component(part, by);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < kLanes; ++k) EXPECT_EQ(by[c][k], 10.0 * k + c) << "component " << c << " of grain " << k;
}

TEST(LaneRecords, ForceResetWeighsFromTheFirstMobileGrainOnAsOneByOne) {
  for (std::size_t n_frozen : {0u, 1u, 3u, 9u})
    for (std::size_t n = n_frozen; n <= n_frozen + 2 * kLanes + 1; ++n)
      for (bool weighed : {true, false}) {
        ParticleStore p;
        for (std::size_t i = 0; i < n; ++i)
          p.add({}, {}, 0.9 + 0.013 * static_cast<double>(i), i < n_frozen ? Family::frozen_static : Family::mobile,
                static_cast<std::uint32_t>(i));
        for (std::size_t i = 0; i < n; ++i) p.f[i] = p.t[i] = {1, 2, 3};  // last step's
        const Vec3 g{0.3, -0.7, -1.0 / 3.0};
        reset_forces(p, g, weighed);
        for (std::size_t i = 0; i < n; ++i) {
          const Vec3 expected = weighed && i >= n_frozen ? p.mass[i] * g : Vec3{};
          EXPECT_EQ(std::memcmp(&p.f[i], &expected, sizeof(Vec3)), 0) << "grain " << i << " of " << n << ", n_frozen " << n_frozen;
          EXPECT_EQ(p.t[i], Vec3{});
        }
      }
}

}  // namespace
}  // namespace dem
