// Time- and azimuth-averaged angular velocity of the mobile grains on an (r, h) grid.
//
// Per bin, omega = sum m (r x v)_z / sum m r_perp^2 over the grains (and samples) in it: the angular
// velocity of the rigid rotation with the bin's angular momentum (the least-squares fit to its momenta). It is well defined on the axis,
// where <v_theta / r> is not. Alongside: the surface-layer profile omega(r) (grains with
// h > H_s - surface_depth), the axial profile omega(h) (grains with r < axis_radius), the packing
// fraction per bin (centre-counted), the height profiles (height_profile.hpp), and the torque the grains exert on the rotating disk.
// Heights h are measured from the top of the bottom layer.
#pragma once

#include <limits>
#include <vector>

#include "measure/block_average.hpp"
#include "measure/height_profile.hpp"
#include "sim/observer.hpp"

namespace dem::measure {

struct OmegaGrid {
  double r_max;               // outer edge of the last radial bin (R_out)
  double h_max;               // upper edge of the last height bin
  double dr = 0.5;            // radial bin width, d
  double dh = 0.5;            // height bin width, d
  double z_bottom = 0.0;      // z of h = 0
  double surface_height;      // top of the surface layer [surface_height - surface_depth, surface_height], d
  double surface_depth = 1.0; // d
  double axis_radius = 1.0;   // d
};

// Every estimate carries two standard errors: `*_err` from the blocking analysis (measure/blocking.hpp)
// and `*_err_fixed` from protocol.blocks fixed blocks (the estimate before the blocking analysis, kept for
// comparison); and the integrated autocorrelation time tau_int (tau; var(mean) = 2 tau_int var / T over
// the averaging time T, white noise: sample_interval / 2) with whether blocking found a plateau (1/0).
struct OmegaResult {
  std::vector<double> r_edges, h_edges;          // bin edges, d
  // [h][r] flattened, row = height bin: omega and errors sqrt(g/d), tau_int tau, plateau 1/0
  std::vector<double> omega, omega_err, omega_err_fixed, omega_tau_int, omega_plateau;
  std::vector<double> count;                     // mean grains per bin per sample
  std::vector<double> packing_fraction;          // [h][r]
  std::vector<double> surface_omega, surface_err, surface_err_fixed, surface_tau_int, surface_plateau,
      surface_count;                             // per r bin
  double surface_height = 0.0;                   // top of the surface layer, d
  std::vector<double> axial_omega, axial_err, axial_err_fixed, axial_tau_int, axial_plateau, axial_count;  // per h bin
  // Torque the grains exert on the rotating disk about +z, m g d: negative while it resists the drive.
  double drive_torque = 0.0, drive_torque_err = 0.0, drive_torque_err_fixed = 0.0;
  double drive_torque_tau_int = 0.0;             // tau
  double drive_torque_plateau = 0.0;             // 1/0
  double sample_interval = 0.0;                  // tau between samples (NaN: not given)
  long samples = 0;
  long blocks = 0;                               // fixed blocks
  HeightProfileResult heights;                   // phi(h), the free-surface height H_m, n(h)
};

class OmegaField final : public Observer {
 public:
  // samples_per_block: samples per fixed averaging block (the fixed-block error needs >= 2 blocks);
  // sample_interval: tau between observe() calls, for the correlation times (NaN: they are NaN).
  OmegaField(OmegaGrid grid, long samples_per_block,
             double sample_interval = std::numeric_limits<double>::quiet_NaN());

  void observe(const Simulation& sim) override;
  OmegaResult result() const;  // closes no block: call after a whole number of fixed blocks
  const OmegaGrid& grid() const { return grid_; }

  // The accumulated sums, to resume an interrupted average bit for bit.
  struct State {
    BlockRatio::State field, surface, axial, torque;
    std::vector<double> volume, field_count, surface_count, axial_count;
    long samples = 0;
    HeightProfile::State heights;
  };
  State state() const;
  void restore(const State& s);  // for a field with the same grid

 private:
  OmegaGrid grid_;
  int nr_, nh_;
  long samples_per_block_;
  double sample_interval_;
  long samples_ = 0;
  BlockRatio field_, surface_, axial_, torque_;
  std::vector<double> volume_;       // summed grain volume per field bin
  std::vector<double> field_count_, surface_count_, axial_count_;
  HeightProfile heights_;
};

}  // namespace dem::measure
