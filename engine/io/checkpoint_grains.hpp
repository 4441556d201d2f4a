// The grains of a checkpoint (state.h5, layout in io/checkpoint.hpp), read as plain numbers: positions,
// radii and ids of the mobile grains, for pictures of a run's final pack. Reads only /particles/{x,
// radius, id} and n_frozen, so figure code can draw a pack without linking the simulator.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace dem::io {

struct CheckpointGrain {
  double x = 0.0, y = 0.0, z = 0.0, radius = 0.0;
  std::int64_t id = 0;
};

// The mobile grains (index >= n_frozen). Throws std::runtime_error if the file is not a shear3d
// checkpoint or its particle arrays disagree in length.
std::vector<CheckpointGrain> read_checkpoint_mobile_grains(const std::filesystem::path& path);

}  // namespace dem::io
