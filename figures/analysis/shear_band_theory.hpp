// Theory curves for the surface position R_c of the shear band (Fig. 1b of Cheng et al. 2006).
//
// Fenistein, van de Meent and van Hecke, PRL 92, 094301 (2004):  1 - R_c/R_s = (H/R_s)^{5/2}.
//
// Unger, Torok, Kertesz and Wolf, PRL 92, 214301 (2004), minimum dissipation: the band is the surface
// of revolution r(z) from the split (R_s, 0) that minimises the dissipation rate, for hydrostatic
// pressure p ~ (H - z) and a rigid jump of the angular velocity across the band, proportional to
//     J = integral of (H - z) r^2 ds.
// The solver minimises the discretised J directly, in two families: open bands r(z) from (R_s, 0) to
// the free surface z = H (end radius free: R_c), and domes z(r) from (R_s, 0) over the axis (height
// there free) below the surface. Each family is a smooth problem with a tridiagonal Hessian, solved by
// Newton's method; the cheaper family wins. When the domes become cheaper R_c drops to 0: a first-order
// jump (Unger et al.: near H = 0.7 R_s). For small H the open band is r = R_s - (H^2 - (H - z)^2)/(2 R_s)
// (the linearised Euler-Lagrange equation), so 1 - R_c/R_s -> (H/R_s)^2 / 2: a check of the solver.
#pragma once

#include <vector>

namespace dem::analysis {

// 1 - (H/R_s)^{5/2}, clamped at 0 (lengths in units of R_s).
double fenistein_rc(double h_over_rs);

struct BandPath {
  bool reaches_surface = false;   // open band (true) or dome closed over the axis (false)
  double end_r = 0.0, end_z = 0.0;  // in R_s
  double cost = 0.0;              // J / R_s^4
  std::vector<double> r, z;       // the path, in R_s
};

struct UngerPrediction {
  BandPath best;                  // the global minimum
  bool has_open = false, has_dome = false;
  BandPath best_open, best_dome;  // the minimum of each family (when it exists)
  double rc_over_rs = 0.0;        // best.reaches_surface ? best.end_r : 0
};
// nodes: points of the discretised band per family.
UngerPrediction unger_band(double h_over_rs, int nodes = 400);

// J of a polyline (trapezoidal rule on each segment), for checking the solver independently.
double band_cost(const std::vector<double>& r, const std::vector<double>& z, double h);

}  // namespace dem::analysis
