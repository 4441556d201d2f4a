// Everything that defines one split-bottom cell run, as plain values in reduced units
// (d = m = g = 1, tau = sqrt(d/g)). Filled from a spec by spec/, consumed by cell_run. Defaults are the
// paper's model (Cheng et al., PRL 96, 038001 (2006)) at a reduced size R_s = 10 d.
#pragma once

#include <cstdint>
#include <string>

#include "contact/contact_params.hpp"
#include "sim/stability_guard.hpp"

namespace dem::scene {

struct CellConfig {
  // geometry
  double split_radius = 10.0;               // R_s, d
  double outer_radius = 1.3018 * 10.0;      // R_out, d (the paper: R_out = 1.3018 R_s)
  double fill_height = 4.0;                 // H, d: mobile grains with centres above are removed
  double bottom_diameter = 1.0;             // diameter of the frozen bottom grains, d
  // The rough bottom: "rings" (concentric rings, scene/bottom_layer.hpp) or "random" (the floor layer of
  // a settled random pack with its holes filled, scene/random_bottom.hpp). Its tops lie at h = 0.
  std::string bottom = "rings";
  bool floor = true;                        // a flat frictional floor under the bottom layer
  // grains
  double diameter = 1.0;                    // mean diameter, d
  double polydispersity = 0.0;              // diameters uniform in [d (1-p), d (1+p)]
  // contact law, drive, gravity
  contact::ContactParams contact;
  double omega = 0.014;                     // angular velocity of the inner disk, sqrt(g/d)
  double gravity = 1.0;                     // g
  // integration
  double dt = 1.0e-4;                       // tau
  double skin = 0.2;                        // Verlet skin, d
  int sort_every_rebuilds = 20;
  GuardParams guard;
  // protocol
  // m g d per grain. Not lower: with the sqrt(delta)-scaled damping the restitution tends to 1 at low
  // impact speed, so rattlers keep the mean kinetic energy near 1e-5 for hundreds of tau in a tall
  // pack; 1e-4 (rms speed 0.014 d/tau) is still 20-100x below the driven flow's kinetic energy.
  double settle_ke_threshold = 1.0e-4;
  double settle_max_time = 200.0;           // tau
  double settle_check_interval = 0.5;       // tau
  double transient_time = 20.0;             // tau of driven flow discarded before averaging
  double average_time = 50.0;               // tau of averaging
  double sample_interval = 0.1;             // tau between samples
  int blocks = 10;                          // equal blocks of the fixed-block error (kept for comparison)
  double checkpoint_interval = 10.0;        // tau between checkpoints of the driven stages; 0: none
  // Averaging to a target (protocol.target_error): after average_time, keep averaging in fixed blocks until
  // the within-run error of target_observable (a name of the analysis, e.g. "R_c_over_Rs") is at most
  // target_error, or max_average_time (0: 10 x average_time) is reached. "" : averaging for average_time.
  std::string target_observable;
  double target_error = 0.0;
  double max_average_time = 0.0;            // tau
  // measurement
  double bin_dr = 0.5, bin_dh = 0.5;        // d
  double surface_depth = 1.0;               // d
  double axis_radius = 1.0;                 // d
  // output
  double snapshot_interval = 0.0;           // tau between H5MD snapshots; 0: none
  bool energy_budget = false;               // keep the driven stages' energy budget (sim/energy_budget.hpp)
  double observables_interval = 0.5;        // tau between samples of the time series (measure/observables.hpp); 0: none
  std::uint64_t seed = 1;

  long steps(double time) const;            // time / dt, rounded
};

}  // namespace dem::scene
