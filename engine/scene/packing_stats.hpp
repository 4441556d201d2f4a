// What a cut pack is: grain counts, its bulk packing fraction and heights (plain numbers: the run file
// reader and the figures use it without the simulator).
#pragma once

#include <cstddef>

namespace dem::scene {

struct PackingStats {
  std::size_t mobile = 0, frozen = 0;
  double bulk_fraction = 0.0;    // packing fraction of the slab 0.2 H_top .. 0.8 H_top (centre-counted)
  double surface_height = 0.0;   // V_grains / (bulk_fraction pi R_out^2): the height of an even pack
  double top_centre = 0.0;       // highest mobile grain centre
};

}  // namespace dem::scene
