// H5MD snapshots: id-ordered whatever the grains' order in memory, with hard-linked step/time and a
// HyperSlab XDMF sidecar; closed by the destructor, discarded on an exception, and refused a changed
// grain set.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/snapshot_writer.hpp"
#include "support/io_fixture.hpp"
#include "support/raw_hdf5.hpp"

namespace {

namespace fs = std::filesystem;
using dem::Vec3;
using dem::test::IoTest;
using dem::test::occurrences;
using dem::test::Raw;
using dem::test::raw_attr;
using dem::test::raw_attr_string;
using dem::test::raw_dims;
using dem::test::raw_doubles;
using dem::test::raw_ints;
using dem::test::raw_object_info;
using dem::test::slurp;

// What frame t sets for grain `id`, so the file can be checked row by row.
Vec3 pos_of(std::uint32_t id, int t) { return {id + 0.25 * t, -1.0 * id, 0.5 * t + 0.125}; }
Vec3 vel_of(std::uint32_t id, int t) { return {1.0 * t, 1.0 * id, -1.0}; }
Vec3 ang_of(std::uint32_t id, int t) { return {0.5, 1.0 * t * id, -2.0 * id}; }

// Two frozen grains then three mobile, ids deliberately unsorted and not contiguous.
dem::ParticleStore small_store() {
  dem::ParticleStore p;
  p.add({0, 0, 0}, {}, 1.0, dem::Family::frozen_rotating, 7);
  p.add({0, 0, 0}, {}, 1.2, dem::Family::frozen_static, 2);
  p.add({0, 0, 0}, {}, 0.9, dem::Family::mobile, 5);
  p.add({0, 0, 0}, {}, 1.1, dem::Family::mobile, 0);
  p.add({0, 0, 0}, {}, 0.8, dem::Family::mobile, 9);
  return p;
}
const std::vector<std::uint32_t> kSortedIds{0, 2, 5, 7, 9};

void set_frame(dem::ParticleStore& p, int t) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = pos_of(p.id[i], t);
    p.v[i] = vel_of(p.id[i], t);
    p.w[i] = ang_of(p.id[i], t);
  }
}

TEST_F(IoTest, H5mdSnapshotsFollowIdOrderWithLinkedSteps) {
  const fs::path path = dir_ / "snap.h5";
  auto p = small_store();
  constexpr int kFrames = 3;
  {
    dem::io::H5mdSnapshotWriter w(path, p, "Test Author", "v0.1-test");
    for (int t = 0; t < kFrames; ++t) {
      p.permute({1, 0, 4, 2, 3});  // as spatial sorting would: frozen range stays in front
      set_frame(p, t);
      w.append(p, 1000L * t, 0.1 * t);
    }
    EXPECT_EQ(w.frames(), kFrames);
    EXPECT_FALSE(fs::exists(path));  // only the temp file until close
    EXPECT_TRUE(has_temp_files());
    w.close();
  }
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(has_temp_files());

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Raw file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  ASSERT_GE(file.id, 0);
  {
    Raw a{H5Aopen_by_name(file.id, "/h5md", "version", H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    Raw space{H5Aget_space(a.id), H5Sclose};
    ASSERT_EQ(H5Sget_simple_extent_npoints(space.id), 2);
    int version[2] = {0, 0};
    ASSERT_GE(H5Aread(a.id, H5T_NATIVE_INT, version), 0);
    EXPECT_EQ(version[0], 1);
    EXPECT_EQ(version[1], 1);
  }
  EXPECT_EQ(raw_attr_string(file.id, "/h5md/author", "name"), "Test Author");
  EXPECT_EQ(raw_attr_string(file.id, "/h5md/creator", "name"), "shear3d");
  EXPECT_EQ(raw_attr_string(file.id, "/h5md/creator", "version"), "v0.1-test");
  EXPECT_EQ(raw_attr<long long>(file.id, "/particles/all/box", "dimension", H5T_NATIVE_LLONG), 3);
  {
    Raw a{H5Aopen_by_name(file.id, "/particles/all/box", "boundary", H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
    Raw type{H5Aget_type(a.id), H5Tclose};
    Raw space{H5Aget_space(a.id), H5Sclose};
    ASSERT_EQ(H5Sget_simple_extent_npoints(space.id), 3);
    const std::size_t width = H5Tget_size(type.id);
    std::string buf(3 * width, '\0');
    ASSERT_GE(H5Aread(a.id, type.id, buf.data()), 0);
    for (int k = 0; k < 3; ++k) EXPECT_STREQ(buf.c_str() + k * width, "none");
  }

  const std::size_t n = kSortedIds.size();
  const char* values[3] = {"/particles/all/position/value", "/particles/all/velocity/value",
                           "/particles/all/angular_velocity/value"};
  Vec3 (*expected[3])(std::uint32_t, int) = {pos_of, vel_of, ang_of};
  for (int e = 0; e < 3; ++e) {
    EXPECT_EQ(raw_dims(file.id, values[e]), (std::vector<hsize_t>{kFrames, n, 3}));
    const auto v = raw_doubles(file.id, values[e]);
    for (int t = 0; t < kFrames; ++t)
      for (std::size_t k = 0; k < n; ++k) {
        const Vec3 x = expected[e](kSortedIds[k], t);
        const std::size_t at = (t * n + k) * 3;
        EXPECT_EQ(v[at], x.x) << values[e] << " frame " << t << " id " << kSortedIds[k];
        EXPECT_EQ(v[at + 1], x.y) << values[e] << " frame " << t << " id " << kSortedIds[k];
        EXPECT_EQ(v[at + 2], x.z) << values[e] << " frame " << t << " id " << kSortedIds[k];
      }
  }
  EXPECT_EQ(raw_ints(file.id, "/particles/all/id"), (std::vector<long long>{0, 2, 5, 7, 9}));
  EXPECT_EQ(raw_ints(file.id, "/particles/all/species"), (std::vector<long long>{0, 2, 0, 1, 0}));
  EXPECT_EQ(raw_doubles(file.id, "/particles/all/radius"), (std::vector<double>{0.55, 0.6, 0.45, 0.5, 0.4}));
  EXPECT_EQ(raw_ints(file.id, "/particles/all/position/step"), (std::vector<long long>{0, 1000, 2000}));
  EXPECT_EQ(raw_doubles(file.id, "/particles/all/position/time"), (std::vector<double>{0.0, 0.1, 0.2}));

  // step and time of velocity and angular_velocity are the very objects of position (hard links).
  for (const char* leaf : {"step", "time"}) {
    const std::string pos = std::string("/particles/all/position/") + leaf;
    const H5O_info_t base = raw_object_info(file.id, pos.c_str());
    EXPECT_EQ(base.rc, 3u) << pos;  // three links to one object
    for (const char* elem : {"velocity", "angular_velocity"}) {
      const std::string other = std::string("/particles/all/") + elem + "/" + leaf;
      const H5O_info_t info = raw_object_info(file.id, other.c_str());
      EXPECT_EQ(info.fileno, base.fileno) << other;
      EXPECT_EQ(info.addr, base.addr) << other;
    }
  }

  // value is chunked, extendible, and shuffled + deflated.
  {
    Raw ds{H5Dopen2(file.id, values[0], H5P_DEFAULT), H5Dclose};
    Raw dcpl{H5Dget_create_plist(ds.id), H5Pclose};
    EXPECT_EQ(H5Pget_layout(dcpl.id), H5D_CHUNKED);
    std::vector<H5Z_filter_t> filters;
    for (int k = 0; k < H5Pget_nfilters(dcpl.id); ++k) {
      unsigned flags = 0;
      std::size_t nelem = 0;
      unsigned cd[8];
      unsigned config = 0;
      filters.push_back(H5Pget_filter2(dcpl.id, static_cast<unsigned>(k), &flags, &nelem, cd, 0, nullptr, &config));
    }
    EXPECT_EQ(filters, (std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE}));
    Raw space{H5Dget_space(ds.id), H5Sclose};
    hsize_t maxdims[3];
    H5Sget_simple_extent_dims(space.id, nullptr, maxdims);
    EXPECT_EQ(maxdims[0], H5S_UNLIMITED);
  }

  const fs::path xdmf = dem::io::H5mdSnapshotWriter::xdmf_path(path);
  EXPECT_EQ(xdmf.filename().string(), "snap.h5.xdmf");
  ASSERT_TRUE(fs::exists(xdmf));
  const std::string text = slurp(xdmf);
  EXPECT_NE(text.find("HyperSlab"), std::string::npos);
  EXPECT_NE(text.find("Dimensions=\"3 5 3\""), std::string::npos);  // T N 3 with T = 3 frames
  EXPECT_EQ(occurrences(text, "<Time "), 3u);
  EXPECT_NE(text.find("3 frames"), std::string::npos);
  EXPECT_NE(text.find("snap.h5:/particles/all/position/value"), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Polyvertex\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"angular_velocity\""), std::string::npos);
  EXPECT_NE(text.find("snap.h5:/particles/all/species"), std::string::npos);
}

TEST_F(IoTest, H5mdWriterClosesFromDestructorAndDiscardsOnException) {
  const fs::path kept = dir_ / "kept.h5";
  auto p = small_store();
  {
    dem::io::H5mdSnapshotWriter w(kept, p, "a", "v");
    set_frame(p, 0);
    w.append(p, 0, 0.0);
  }  // destructor closes
  EXPECT_TRUE(fs::exists(kept));
  EXPECT_TRUE(fs::exists(dem::io::H5mdSnapshotWriter::xdmf_path(kept)));

  const fs::path lost = dir_ / "lost.h5";
  try {
    dem::io::H5mdSnapshotWriter w(lost, p, "a", "v");
    w.append(p, 0, 0.0);
    throw std::runtime_error("the run blew up");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(lost));
  EXPECT_FALSE(fs::exists(dem::io::H5mdSnapshotWriter::xdmf_path(lost)));
  EXPECT_FALSE(has_temp_files());
}

TEST_F(IoTest, H5mdWriterRejectsAChangedGrainSet) {
  auto p = small_store();
  dem::io::H5mdSnapshotWriter w(dir_ / "s.h5", p, "a", "v");
  auto fewer = p;
  fewer.remove_if_not({true, true, true, true, false});
  EXPECT_THROW(w.append(fewer, 0, 0.0), std::runtime_error);
  auto other = small_store();
  other.id[4] = 42;
  EXPECT_THROW(w.append(other, 0, 0.0), std::runtime_error);
  w.append(p, 0, 0.0);
  w.close();
  EXPECT_EQ(w.frames(), 1);
}

}  // namespace
