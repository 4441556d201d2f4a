// PackingStats as attributes of an HDF5 group (mobile, frozen, bulk_fraction, surface_height,
// top_centre): one layout for run files (/packing) and cell checkpoints (/protocol).
#pragma once

#include <string>

#include "io/h5_file.hpp"
#include "scene/packing_stats.hpp"

namespace dem::io {

void write_packing_attributes(H5File& f, const std::string& group, const scene::PackingStats& p);
scene::PackingStats read_packing_attributes(const H5File& f, const std::string& group);

}  // namespace dem::io
