#include "io/checkpoint_grains.hpp"

#include <stdexcept>
#include <string>

#include "io/h5_file.hpp"

namespace dem::io {

std::vector<CheckpointGrain> read_checkpoint_mobile_grains(const std::filesystem::path& path) {
  const H5File f = H5File::open_read(path);
  const auto fail = [&](const std::string& why) { throw std::runtime_error(path.string() + ": " + why); };
  if (!f.has_attribute("/", "format") || f.read_attribute_string("/", "format") != "shear3d-checkpoint")
    fail("not a shear3d checkpoint");
  const auto x = f.read_doubles("/particles/x");
  const auto radius = f.read_doubles("/particles/radius");
  const auto id = f.read_int64s("/particles/id");
  if (x.dims.size() != 2 || x.dims[1] != 3) fail("/particles/x is not [N][3]");
  const std::size_t n = x.dims[0];
  if (radius.values.size() != n || id.values.size() != n) fail("/particles/{x,radius,id} disagree in length");
  const std::int64_t n_frozen = f.read_attribute_int64("/", "n_frozen");
  if (n_frozen < 0 || static_cast<std::size_t>(n_frozen) > n) fail("n_frozen out of range");
  std::vector<CheckpointGrain> out;
  for (std::size_t i = static_cast<std::size_t>(n_frozen); i < n; ++i)
    out.push_back({x.values[3 * i], x.values[3 * i + 1], x.values[3 * i + 2], radius.values[i], id.values[i]});
  return out;
}

}  // namespace dem::io
