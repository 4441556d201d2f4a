// Reading LAMMPS's fix ave/chunk output: blocks, chunks, values; malformed files named by file:line.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "io/lammps_chunks.hpp"

namespace dem::io {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

const char* kHeader = "# Chunk-averaged data for fix f and group mobile\n# Timestep Number-of-chunks Total-count\n"
                      "# Chunk Coord1 Coord2 Ncount v_lz v_mr2\n";

TEST(LammpsChunks, ReadsEveryBlockAndChunk) {
  const auto path = write("chunks_ok.txt", std::string(kHeader) +
                                               "500 2 3\n  1 0.25 0.25 1 0.5 2.0\n  2 0.25 0.75 2 -0.25 4.0\n"
                                               "1000 2 3\n  1 0.25 0.25 0 0 0\n  2 0.25 0.75 3 1e-3 1.5e+1\n");
  const auto blocks = read_lammps_chunks(path, 2);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].step, 500);
  EXPECT_EQ(blocks[0].count, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(blocks[0].values[1], (std::vector<double>{-0.25, 4.0}));
  EXPECT_EQ(blocks[1].count[1], 3.0);
  EXPECT_EQ(blocks[1].values[1], (std::vector<double>{1e-3, 15.0}));
}

TEST(LammpsChunks, MalformedFilesAreNamedByLine) {
  const auto expect_error = [](const std::string& name, const std::string& text, const std::string& where) {
    const auto path = write(name, std::string(kHeader) + text);
    try {
      read_lammps_chunks(path, 2);
      ADD_FAILURE() << "no error for " << name;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path + ":" + where), std::string::npos) << e.what();
    }
  };
  expect_error("chunks_short.txt", "500 2 3\n  1 0.25 0.25 1 0.5 2.0\n", "5: the file ends");
  expect_error("chunks_word.txt", "500 1 3\n  1 0.25 0.25 1 x 2.0\n", "5: 'x' is not a number");
  expect_error("chunks_order.txt", "500 2 3\n  2 0.25 0.25 1 0.5 2.0\n  1 0 0 1 1 1\n", "5: chunk 1 expected");
  expect_error("chunks_head.txt", "500 2\n", "4: expected '<timestep>");
  EXPECT_THROW(read_lammps_chunks(::testing::TempDir() + "no_such_chunks.txt", 2), std::runtime_error);
}

}  // namespace
}  // namespace dem::io
