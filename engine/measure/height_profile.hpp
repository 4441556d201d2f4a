// Profiles along the height of the mobile grains, averaged over samples:
//  - the packing fraction phi(h) in thin slices (0.05 d), each grain cut exactly into the slices it
//    spans (a sphere of radius R centred at h_c puts pi (R^2 u - u^3/3) between its bounds u = h - h_c),
//    over the cell's cross-section pi R_out^2; from it the free-surface height H_m, where phi falls to
//    half its bulk value (the mean over the middle half of the pack), read from the top down;
//  - the grain-centre density n(h) (centres per d^3) in 0.1 d slices over the first few d above the
//    bottom, away from the wall (r < R_out - 1 d): the layering a bottom imposes.
// Heights h are measured from the top of the bottom layer (z = z_bottom).
#pragma once

#include <vector>

#include "measure/height_profile_result.hpp"
#include "particles/particle_store.hpp"

namespace dem::measure {

struct HeightProfileGrid {
  double r_max;                 // R_out
  double h_max;                 // top of the phi slices, d
  double z_bottom = 0.0;
  double phi_dh = 0.05;         // d
  double density_dh = 0.1;      // d
  double density_lo = -1.0;     // n(h) from here ...
  double density_hi = 5.0;      // ... to here, d
  double density_wall_gap = 1.0;  // n(h) counts centres with r < r_max - this, d
};


class HeightProfile {
 public:
  explicit HeightProfile(HeightProfileGrid grid);
  void add_sample(const ParticleStore& p);     // the mobile grains of one sample (all of them: no ghosts)
  HeightProfileResult result() const;

  struct State {
    std::vector<double> volume, centres;
    long samples = 0;
  };
  State state() const { return {volume_, centres_, samples_}; }
  void restore(const State& s);

 private:
  HeightProfileGrid grid_;
  int n_phi_, n_density_;
  std::vector<double> volume_, centres_;       // summed over samples
  long samples_ = 0;
};

// H_m of a packing-fraction profile (slices of width dh from h = 0): where phi falls to half the mean
// over the slices whose centres lie in the middle half [h_top / 4, 3 h_top / 4] of the filled range.
double free_surface_height(const std::vector<double>& phi_edges, const std::vector<double>& phi, double* bulk = nullptr);

}  // namespace dem::measure
