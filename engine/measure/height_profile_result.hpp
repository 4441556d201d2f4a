// The packing fraction and grain-centre density against height (measure/height_profile.hpp measures
// them): plain numbers, read back from run files without the simulator.
#pragma once

#include <vector>

namespace dem::measure {

struct HeightProfileResult {
  std::vector<double> phi_edges, phi;          // [n + 1] edges (d), [n] packing fraction
  std::vector<double> density_edges, density;  // [m + 1] edges (d), [m] centres per d^3
  double bulk_fraction = 0.0;                  // phi's mean over the middle half of the pack
  double free_surface_height = 0.0;            // H_m, d (NaN without grains)
};

}  // namespace dem::measure
