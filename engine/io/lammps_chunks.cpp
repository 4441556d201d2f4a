#include "io/lammps_chunks.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dem::io {

std::vector<ChunkBlock> read_lammps_chunks(const std::filesystem::path& path, std::size_t n_values) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::vector<ChunkBlock> blocks;
  std::string line;
  long line_no = 0;
  auto bad = [&](const std::string& what) {
    throw std::runtime_error(path.string() + ":" + std::to_string(line_no) + ": " + what);
  };
  auto numbers = [&](const std::string& s) {
    std::istringstream is(s);
    std::vector<double> v;
    std::string word;
    while (is >> word) {
      std::size_t used = 0;
      try {
        v.push_back(std::stod(word, &used));
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != word.size()) bad("'" + word + "' is not a number");
    }
    return v;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const auto head = numbers(line);
    if (head.size() != 3) bad("expected '<timestep> <chunks> <total count>'");
    ChunkBlock b;
    b.step = static_cast<long>(head[0]);
    const auto chunks = static_cast<std::size_t>(head[1]);
    for (std::size_t c = 0; c < chunks; ++c) {
      if (!std::getline(in, line)) bad("the file ends inside a block of " + std::to_string(chunks) + " chunks");
      ++line_no;
      const auto v = numbers(line);
      if (v.size() < 2 + n_values) bad("a chunk line needs its ID, Ncount and " + std::to_string(n_values) + " values");
      if (static_cast<std::size_t>(v[0]) != c + 1) bad("chunk " + std::to_string(c + 1) + " expected");
      b.count.push_back(v[v.size() - n_values - 1]);
      b.values.emplace_back(v.end() - static_cast<std::ptrdiff_t>(n_values), v.end());
    }
    blocks.push_back(std::move(b));
  }
  return blocks;
}

}  // namespace dem::io
