// Cell checkpoints: a mid-average checkpoint of an older shear3d (without the blocking accumulators) is
// refused, one outside the averaging stage still reads.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "support/io_fixture.hpp"
#include "support/raw_hdf5.hpp"

namespace {

namespace fs = std::filesystem;
using dem::test::IoTest;
using dem::test::Raw;
using dem::test::same_bits;

TEST_F(IoTest, AveragingCheckpointOfAnOlderShear3dIsRefused) {
  // A mid-average checkpoint without the blocking accumulators (no /field/accumulators: an older
  // shear3d) cannot be continued: reading it fails, and a run then starts afresh as for any unreadable
  // checkpoint. One outside the averaging stage (a transient checkpoint, a pack) still reads.
  dem::scene::CellCheckpoint k;
  k.field.field.blocking.shift = {0.5};
  k.field.field.blocking.shift_set = {1};
  for (const char* stage : {"average", "transient"}) {
    k.stage = stage;
    const fs::path file = dir_ / (std::string(stage) + ".h5");
    dem::io::write_cell_checkpoint(file, k);
    const auto back = dem::io::read_cell_checkpoint(file);
    EXPECT_TRUE(same_bits(back.field.field.blocking.shift, {0.5}));
    {
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      Raw f{H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
      ASSERT_GE(f.id, 0);
      ASSERT_GE(H5Adelete_by_name(f.id, "/field", "accumulators", H5P_DEFAULT), 0);
    }
    if (k.stage == "average") {
      try {
        (void)dem::io::read_cell_checkpoint(file);
        ADD_FAILURE() << "no exception";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("older shear3d"), std::string::npos) << e.what();
      }
    } else {
      EXPECT_NO_THROW((void)dem::io::read_cell_checkpoint(file));
    }
  }
}

TEST_F(IoTest, UnreadableCheckpointIsAnInputErrorNamingFileAndObject) {
  // Found by the checkpoint fuzzer (tests/fuzz): HDF5's errors (a truncated file, a missing attribute, a
  // dataset of strings) and the reader's own left read_cell_checkpoint as std::runtime_errors, so
  // `shear3d export-lammps` exited 1, not 2 (bad input). Each is now an InputError naming the file and
  // the dataset or attribute.
  dem::scene::CellCheckpoint k;
  k.stage = "final";
  k.sim.particles.add({0.0, 0.0, 1.0}, {}, 1.0, dem::Family::mobile, 0);
  const fs::path file = dir_ / "state.h5";
  auto message = [&] {
    try {
      (void)dem::io::read_cell_checkpoint(file);
    } catch (const dem::InputError& e) {
      return std::string(e.what());
    } catch (const std::exception& e) {
      return std::string("not an InputError: ") + e.what();
    }
    return std::string("accepted");
  };
  dem::io::write_cell_checkpoint(file, k);
  const auto size = fs::file_size(file);
  fs::resize_file(file, size / 2);
  EXPECT_EQ(message().rfind("HDF5 (" + file.string() + "): cannot open file", 0), 0u) << message();
  dem::io::write_cell_checkpoint(file, k);
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Raw f{H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(H5Adelete_by_name(f.id, "/protocol", "settle_time", H5P_DEFAULT), 0);
  }
  EXPECT_NE(message().find("cannot open attribute 'settle_time' of '/protocol'"), std::string::npos) << message();
  dem::io::write_cell_checkpoint(file, k);
  {
    Raw f{H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose};
    ASSERT_GE(H5Ldelete(f.id, "/particles/mass", H5P_DEFAULT), 0);
  }
  EXPECT_EQ(message(), file.string() + ": dataset '/particles/mass' has 0 rows, but attribute 'grains' of '/particles' says 1 (missing?)");
}

}  // namespace
