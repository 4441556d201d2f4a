// The fits the paper's figures are made of, on profiles of omega/Omega with their standard errors.
// Numerics only: no files, no specs.
#pragma once

#include <vector>

#include "analysis/least_squares.hpp"

namespace dem::analysis {

// Surface profile (Fig. 1b): omega(r)/Omega = A [1 + erf((R_c - r)/W)] / 2, the error-function shape of
// Fenistein et al., Nature 425, 256 (2003), with the amplitude A free (A = omega_0/Omega < 1 once
// H > H*). R_c is then where the shear rate |d omega/dr| peaks, the paper's definition of R_c.
struct SurfaceFit {
  double amplitude = 0.0, R_c = 0.0, width = 0.0;
  double amplitude_err = 0.0, R_c_err = 0.0, width_err = 0.0;
  double chi2_per_dof = 0.0;
  bool converged = false;
};
SurfaceFit fit_surface_profile(const std::vector<double>& r, const std::vector<double>& ratio,
                               const std::vector<double>& ratio_err, double split_radius);

// Axial profile at r = 0 (Fig. 4): omega(h)/Omega = a + (1 - a) exp(-h^2 / (2 sigma^2)) (Cheng et al. 2006).
struct AxialFit {
  double offset = 0.0, sigma = 0.0;  // a, sigma (d)
  double offset_err = 0.0, sigma_err = 0.0;
  double chi2_per_dof = 0.0;
  bool converged = false;
};
AxialFit fit_axial_profile(const std::vector<double>& h, const std::vector<double>& ratio,
                           const std::vector<double>& ratio_err, double fill_height);

// R_c by the paper's definition, "the radial position where the shear rate has its maximum": the
// maximum of -d(omega/Omega)/dr from centred differences of the profile smoothed over three bins
// (weights 1/4, 1/2, 1/4), refined by a parabola through the peak and its neighbours. NaN if the profile
// has fewer than 7 points or the maximum sits at an end of the searched bins (the third to the
// third-last: the bins by the axis are the noisiest).
double max_shear_radius(const std::vector<double>& r, const std::vector<double>& ratio);

// The errors the fits weight with: the measured standard error combined with a floor of 1% of Omega.
// Neither law is exact (both are empirical shapes), and without a floor the rigidly rotating core, whose
// block errors are ~1e-4, would alone decide the fit.
std::vector<double> fit_weights(const std::vector<double>& ratio_err);

}  // namespace dem::analysis
