// The moves the passes in lanes make (core/lane_transpose.hpp, core/lane_mask.hpp), against what they
// promise lane by lane: records transposed into lanes, masks as bits, the true lanes' indices packed in
// order, the bits spread to bytes. Exhaustive over the masks of kLanes lanes; built for each
// instruction set like test_pair_kernel, since each has its own code.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/lane_mask.hpp"
#include "core/lane_transpose.hpp"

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

    const std::uint64_t bytes = spread_to_bytes(bits);
    for (int j = 0; j < 8; ++j) ASSERT_EQ((bytes >> (8 * j)) & 0xffu, j < kLanes ? (bits >> j) & 1u : 0u) << "mask " << bits;
  }
}

}  // namespace
}  // namespace dem
