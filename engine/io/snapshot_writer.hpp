// H5MD 1.1 particle snapshots of a fixed grain set, plus an XDMF 2 sidecar so ParaView can open them.
//
// Layout of <path> (reduced units: positions d, velocities sqrt(g d), angular velocities sqrt(g/d),
// times tau; T frames, N grains):
//   /h5md                          attr version = {1, 1}
//   /h5md/author                   attr name
//   /h5md/creator                  attrs name = "shear3d", version
//   /particles/all/box             attrs dimension = 3, boundary = {"none", "none", "none"} (no edges)
//   /particles/all/position/       step int64 [T], time float64 [T],
//                                  value float64 [T][N][3] (chunked one frame, shuffle + deflate)
//   /particles/all/velocity/       step, time: hard links to position's; value [T][N][3]
//   /particles/all/angular_velocity/  likewise (a non-standard element, which H5MD allows)
//   /particles/all/radius          float64 [N]
//   /particles/all/species         int64 [N]: 0 mobile, 1 frozen_rotating, 2 frozen_static
//   /particles/all/id              int64 [N]
// Row k is the same grain in every frame: rows are ordered by grain id (the store itself is reordered
// by spatial sorting), so id is ascending.
//
// The sidecar is <path> with ".xdmf" appended (run.h5 -> run.h5.xdmf, never clobbering a sibling that
// shares the stem): a temporal collection of Uniform Polyvertex grids whose geometry and vector
// attributes are HyperSlabs into the value datasets. Open it with ParaView's "XDMF Reader" (Xdmf2);
// the Xdmf3 readers see 0 points in HyperSlab files.
//
// The .h5 is written to a temp file and renamed into place by close(); the sidecar is written (also
// atomically) after it, so it never points at a missing file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/h5_file.hpp"
#include "particles/particle_store.hpp"

namespace dem::io {

class H5mdSnapshotWriter {
 public:
  // Fixes the grain set (ids, radii, species) from `p`; throws if it is empty or has duplicate ids.
  H5mdSnapshotWriter(const std::filesystem::path& path, const ParticleStore& p, const std::string& author,
                     const std::string& creator_version);
  H5mdSnapshotWriter(const H5mdSnapshotWriter&) = delete;
  H5mdSnapshotWriter& operator=(const H5mdSnapshotWriter&) = delete;
  // Closes (errors are reported to stderr, not thrown). If the writer is destroyed by an exception
  // unwinding the stack, the snapshots are discarded instead; call close() first to keep them.
  ~H5mdSnapshotWriter();

  // Appends one frame; throws if `p` does not hold exactly the grains (ids) of the constructor's store.
  void append(const ParticleStore& p, long step, double time);
  // Renames the .h5 into place and writes the sidecar. A no-op once closed.
  void close();

  long frames() const { return static_cast<long>(times_.size()); }
  std::size_t grains() const { return ids_.size(); }
  const std::filesystem::path& path() const { return path_; }
  static std::filesystem::path xdmf_path(const std::filesystem::path& h5_path);

 private:
  std::vector<std::uint32_t> rows_by_id(const ParticleStore& p) const;
  void write_xdmf() const;

  std::filesystem::path path_;
  AtomicPath h5_;
  std::optional<H5File> file_;
  std::vector<std::uint32_t> ids_;  // ascending: row k holds grain ids_[k]
  std::vector<double> times_;       // of the frames written
  bool closed_ = false;
  int uncaught_at_start_;
};

}  // namespace dem::io
