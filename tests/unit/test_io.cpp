// The I/O layer's file primitives: AtomicPath (a temp file committed by rename, or nothing), text
// outputs written atomically and left alone when unchanged, and H5File errors that name the object.
// The rest, one concept a file: test_io_run_file.cpp (run files round-trip bit for bit),
// _run_file_layout (their layout through the raw HDF5 API), _checkpoint, _snapshots (H5MD).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"
#include "io/text_file.hpp"
#include "support/io_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using dem::test::IoTest;
using dem::test::slurp;

TEST_F(IoTest, AtomicPathWithoutCommitLeavesNothing) {
  const fs::path final_path = dir_ / "sub" / "out.dat";
  fs::path temp;
  {
    dem::io::AtomicPath a(final_path);
    temp = a.temp();
    EXPECT_EQ(temp.parent_path(), final_path.parent_path());
    EXPECT_EQ(temp.filename().string(), "out.dat.tmp." + std::to_string(::getpid()));
    EXPECT_TRUE(fs::is_directory(final_path.parent_path()));
    std::ofstream(temp) << "half-written";
    EXPECT_TRUE(fs::exists(temp));
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_FALSE(fs::exists(final_path));

  {
    dem::io::AtomicPath a(final_path);
    std::ofstream(a.temp()) << "complete";
    a.commit();
    EXPECT_TRUE(a.committed());
    EXPECT_THROW(a.commit(), std::runtime_error);
  }
  EXPECT_EQ(slurp(final_path), "complete");
  EXPECT_FALSE(has_temp_files());
}

TEST_F(IoTest, TextOutputsAreAtomicAndUnchangedTextLeavesTheFileAlone) {
  const fs::path path = dir_ / "plan" / "plan.mk";
  EXPECT_TRUE(dem::io::write_text_if_changed(path, "all: runs\n"));
  EXPECT_EQ(dem::io::read_text(path), "all: runs\n");
  // The same text again: the file (and the timestamp make compares) is untouched.
  const auto t0 = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(path, t0);
  EXPECT_FALSE(dem::io::write_text_if_changed(path, "all: runs\n"));
  EXPECT_EQ(fs::last_write_time(path), t0);
  EXPECT_TRUE(dem::io::write_text_if_changed(path, "all: runs figs\n"));
  EXPECT_NE(fs::last_write_time(path), t0);
  EXPECT_EQ(dem::io::read_text(path), "all: runs figs\n");
  EXPECT_FALSE(has_temp_files());
  EXPECT_THROW(dem::io::read_text(dir_ / "absent.json"), std::runtime_error);
}

TEST_F(IoTest, H5FileErrorsNameTheObject) {
  try {
    (void)dem::io::H5File::open_read(dir_ / "missing.h5");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5"), std::string::npos) << e.what();
  }
  const fs::path path = dir_ / "f.h5";
  {
    auto f = dem::io::H5File::create(path);
    f.write_doubles("/a/b/x", std::vector<double>{1.0, 2.0, 3.0, 4.0, 5.0, 6.0}, {2, 3});
    f.set_attribute("/a", "n", 3);
    EXPECT_THROW(f.write_doubles("/a/b/y", std::vector<double>{1.0}, {2}), std::runtime_error);
    f.close();
  }
  const auto f = dem::io::H5File::open_read(path);
  EXPECT_TRUE(f.exists("/a/b/x"));
  EXPECT_FALSE(f.exists("/a/b/x/z"));
  EXPECT_FALSE(f.exists("/nope/deeper"));
  EXPECT_EQ(f.read_doubles("/a/b/x").dims, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(f.read_attribute_int64("/a", "n"), 3);
  try {
    (void)f.read_doubles("/a/nope");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/a/nope"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)f.read_string("/a/b/x"), std::runtime_error);
}

}  // namespace
