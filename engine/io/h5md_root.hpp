// H5MD 1.1's root group, which makes an HDF5 file an H5MD file (snapshots, final states, run files' series).
#pragma once

#include <string>

#include "io/h5_file.hpp"

namespace dem::io {

// /h5md: attr version = {1, 1}; /h5md/author attr name; /h5md/creator attrs name = "shear3d", version.
void write_h5md_root(H5File& f, const std::string& author, const std::string& creator_version);

}  // namespace dem::io
