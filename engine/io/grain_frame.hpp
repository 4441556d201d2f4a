// The grains of a final state as plain numbers, for pictures of a run (shear3d view): from an H5MD file
// (final.h5 or snapshots.h5, layout in io/snapshot_writer.hpp; its last frame) or a checkpoint (state.h5,
// io/checkpoint.hpp). Reads HDF5 only, so figure code can draw a state without linking the simulator.
// Reduced units: positions d, velocities sqrt(g d).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace dem::io {

struct GrainFrame {
  std::vector<double> x, y, z, vx, vy, vz, radius;  // [N]
  std::vector<std::int64_t> family;                // [N] 0 mobile, 1 frozen_rotating, 2 frozen_static
  std::size_t size() const { return x.size(); }
};

// Throws std::runtime_error if the file is neither (or its arrays disagree in length).
GrainFrame read_grain_frame(const std::filesystem::path& path);

}  // namespace dem::io
