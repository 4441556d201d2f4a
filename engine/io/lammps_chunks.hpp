// Output files of LAMMPS's fix ave/chunk (https://docs.lammps.org/fix_ave_chunk.html), as written by
// bench/lammps/split_bottom_flow.in: '#' comment lines, then per output step a line
// "<timestep> <chunks> <total count>" and one line per chunk "<chunk> <coord...> <Ncount> <value...>".
// With norm all each value is the per-atom mean over the block's samples and Ncount the mean atoms per
// sample, so Ncount x value is the block's per-sample sum.
#pragma once

#include <filesystem>
#include <vector>

namespace dem::io {

struct ChunkBlock {
  long step = 0;
  // per chunk (chunk ID - 1): Ncount, then the values in the order of the fix's arguments
  std::vector<double> count;
  std::vector<std::vector<double>> values;  // [chunk][value]
};

// Every block of the file; `values` is the number of values after Ncount. Throws std::runtime_error
// naming file:line on anything malformed (a short or non-numeric line, chunk IDs out of order).
std::vector<ChunkBlock> read_lammps_chunks(const std::filesystem::path& path, std::size_t values);

}  // namespace dem::io
