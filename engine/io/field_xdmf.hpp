// The XDMF 2 sidecar of a run file's time-averaged (r, h) fields, so ParaView opens them as a picture:
// <run.h5>.xdmf, one Uniform grid "field" on a 2DRectMesh (VXVY geometry: x = r from /bins/r_edges,
// y = h from /bins/h_edges, both d; the last radial edge is clamped to R_out, so the spacing is not
// uniform). Its cell-centred scalars are the [n_h][n_r] datasets of /field (omega, omega_err, ...,
// count, packing_fraction: io/run_file.hpp), referenced by HDF5 path, not copied; omega_over_Omega is
// an XDMF Function of /field/omega and the disk's Omega (/parameters omega). Open it with ParaView's
// "XDMF Reader" (Xdmf2).
#pragma once

#include <filesystem>

namespace dem::io {

// run.h5 -> run.h5.xdmf (beside it; the reference to the .h5 is by file name, relative).
std::filesystem::path field_xdmf_path(const std::filesystem::path& run_h5);

// Reads the shapes from `run_h5` and writes its sidecar atomically; returns the sidecar's path. Throws
// std::runtime_error if the file lacks /bins edges or /field/omega of shape [n_h][n_r].
std::filesystem::path write_field_xdmf(const std::filesystem::path& run_h5);

}  // namespace dem::io
