// Time series of a driven cell: what shows whether the flow reached steady state before averaging (the
// paper averages its simulation only once it has) and how the disk torque, the kinetic energy and the
// contacts behave. One sample every `every` steps of the driven stages, each an instantaneous value:
//   ke_translational, ke_rotational   sum 1/2 m v^2, sum 1/2 I w^2 over the mobile grains, m g d
//   contacts                          grain-grain contacts with a mobile grain (frozen-frozen pairs left out)
//   overlap_mean, overlap_max         of delta / d over those contacts, d the pair's mean diameter
//   coordination                      contacts per mobile grain, (2 C_mobile-mobile + C_mobile-frozen) / N_mobile
//   drive_torque                      torque the grains exert on the rotating disk about +z, m g d (negative
//                                     while it resists the drive; the convention of measure/omega_field.hpp)
//   omega_0                           sum m (r x v)_z / sum m r^2 over the surface-layer grains with
//                                     r < axis_radius: omega_0 of the paper's Fig. 1, sqrt(g/d)
//   omega_0_moment                    that sum m r^2, m d^2: a grain close to the axis makes one sample's
//                                     ratio huge, so averages over samples weight each by it (the ratio of
//                                     sums, as the averaged field's omega_0 is)
//   surface_omega [k]                 the same in the surface layer within +-window of each radius r_k
//   energy_* (energy budget runs)     the budget's running terms (sim/energy_budget.hpp), m g d
// The surface layer is that of the averaged field: h > surface_height - surface_depth. A bin only on-axis
// grains or none occupy gives NaN (0/0), as in the field. Contacts are found from the positions alone
// (a cell grid over every grain), so serial and distributed runs count them alike.
#pragma once

#include <string>
#include <vector>

#include "measure/observable_series.hpp"
#include "sim/observer.hpp"

namespace dem {
struct ParticleStore;
struct EnergyBudget;
}  // namespace dem

namespace dem::measure {

struct ObservableGeometry {
  double surface_height = 0.0;       // top of the surface layer, d (h from the top of the bottom layer)
  double surface_depth = 1.0;        // d
  double axis_radius = 1.0;          // d
  double z_bottom = 0.0;             // z of h = 0
  std::vector<double> surface_radii; // d, where surface_omega is sampled
  double surface_window = 1.0;       // half width of each radius's ring, d
};

// One sample's values, in the order of observable_names(with_energy), from the grains (all of them, as
// an observer sees them) and the energy budget if the run keeps one.
std::vector<double> sample_observables(const ParticleStore& p, const ObservableGeometry& g, const EnergyBudget* energy);
// The column layout sample_observables fills (names, units, widths; values empty).
std::vector<ObservableColumn> observable_columns(const ObservableGeometry& g, bool with_energy);

class ObservableRecorder final : public Observer {
 public:
  ObservableRecorder(ObservableGeometry geometry, long every, bool with_energy);
  void observe(const Simulation& sim) override;
  const ObservableSeries& series() const { return series_; }
  // Continues a series taken from a checkpoint; throws std::invalid_argument if its layout differs.
  void restore(ObservableSeries s);

 private:
  ObservableGeometry geometry_;
  bool with_energy_;
  ObservableSeries series_;
};

}  // namespace dem::measure
