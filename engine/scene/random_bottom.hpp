// The rough bottom as the paper's "layer of frozen particles" in its random form: the grains resting on
// the floor of a settled random packing, frozen (Cheng et al. 2006 give no more; LAMMPS-type split-bottom
// studies take the lowest layer of a settled pack).
//
// Such a layer has holes (~0.87 grains per d^2 against 1.155 for a dense monolayer): a mobile grain
// that sinks into one at r = R_s is ground between a rotating and a resting bottom grain. The holes are
// therefore filled: while some point of the layer lies farther than max_clearance from every bottom
// centre (layer_clearance.hpp), a frozen grain is added at the farthest such point, in the layer's plane
// (frozen grains never interact, so a filler may overlap its neighbours). The rotating grains alone
// cover r < R_s and the resting ones alone r >= R_s, so the bound holds however far the disk has turned. With max_clearance = 0.75 d_b
// no grain of diameter d_b gets its centre within sqrt(1 - 0.75^2) = 0.66 d_b of the mid-plane (the rings
// bottom's bound is 0.7 d_b, hence 0.71 d_b), and its contacts with the layer lean at least 41 degrees
// from the horizontal: tan 41 = 0.88 > mu = 0.5, so a grain pushed sideways climbs out instead of
// jamming between a rotating and a resting grain.
#pragma once

#include <cstdint>

#include "contact/contact_params.hpp"
#include "core/rng.hpp"
#include "particles/particle_store.hpp"
#include "scene/layer_clearance.hpp"

namespace dem::scene {

struct RandomBottomParams {
  double split_radius = 10.0;        // R_s: grains with r < R_s rotate, the others rest
  double outer_radius = 13.018;      // R_out: the cylinder wall the source pack settles in
  double diameter = 1.0;             // d_b
  double z_center = -0.5;            // where the layer's centres go (tops at z_center + d_b / 2)
  double max_clearance = 0.75;       // times d_b
  contact::ContactParams contact;    // the law the source pack settles with
  double dt = 1.0e-4;                // tau
  double settle_ke_threshold = 1.0e-4;
  double layers = 2.5;               // source pack depth in grain layers
};

struct RandomBottomReport {
  LayerRoughness source;             // the floor layer of the settled pack, before filling
  LayerRoughness source_lowest;      // every grain of the pack with its centre below d_b (for its height spread)
  LayerRoughness layer;              // the bottom as laid (after filling)
  std::size_t filled = 0;            // grains added into holes
  double settle_time = 0.0;          // tau the source pack took to settle
};

// Settles a pack of grains of diameter d_b on a flat floor in the cylinder, keeps the grains resting on
// the floor, fills its holes, moves the layer to z_center and appends it (ids from first_id on).
RandomBottomReport add_random_bottom(ParticleStore& p, const RandomBottomParams& params, Rng& rng,
                                     std::uint32_t first_id);

}  // namespace dem::scene
