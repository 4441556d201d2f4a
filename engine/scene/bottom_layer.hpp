// The rough bottom of the split-bottom cell: one layer of frozen grains, laid as concentric rings.
//
// geometry.bottom = "rings". Why rings and not simply the lowest layer of a random packing: grains that
// sink into the holes of a random layer near r = R_s get ground between rotating and resting bottom
// grains and shot out of the cell (seen in LAMMPS at R_s = 10 d); random_bottom.hpp is the random layer
// with those holes closed. Rings are spaced radially by s_r ~ sqrt(3)/2 d_b and, within a ring,
// by at least d_b, so the widest hole (tested: every point of the layer lies within 0.7 d_b of a bottom
// centre, whatever the rings' relative rotation) keeps any grain of diameter >= 0.4 d_b out of the layer, including at the split,
// which is placed midway between two rings. Each ring has a random phase, so the layer is rough.
// Grains with r < R_s rotate with the disk; the others rest.
#pragma once

#include <cstdint>

#include "core/rng.hpp"
#include "particles/particle_store.hpp"

namespace dem::scene {

struct BottomLayerParams {
  double split_radius;    // R_s
  double outer_radius;    // R_out: rings stop at R_out - d_b / 2
  double diameter = 1.0;  // d_b of the bottom grains
  double z_center = -0.5; // height of the bottom grains' centres (their tops at z_center + d_b/2)
};

// Radial spacing of the rings: at most sqrt(3)/2 d_b, adjusted so that R_s falls midway between rings.
double ring_spacing(const BottomLayerParams& params);

// Appends the layer's grains (ids from first_id on) and returns how many were added.
std::size_t add_ring_bottom(ParticleStore& p, const BottomLayerParams& params, Rng& rng, std::uint32_t first_id);

}  // namespace dem::scene
