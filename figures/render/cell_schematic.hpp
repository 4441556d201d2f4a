// The split-bottom cell as a schematic cross-section (Fig. 1 inset): the pack of height H in the cylinder
// of radius R_out, the bottom split at R_s into the turning disk and the resting ring, and a shear band
// r(z) from the split to the surface. Lengths in R_s; the picture spans r in [-r_out, r_out].
#pragma once

#include <cstdint>
#include <vector>

namespace dem::render {

std::vector<std::uint8_t> draw_cell_schematic(double h, double r_out, const std::vector<double>& band_r,
                                              const std::vector<double>& band_z, int width, int height);

}  // namespace dem::render
