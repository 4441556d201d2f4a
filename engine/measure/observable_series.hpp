// A run's time series as plain numbers (measure/observables.hpp records them; run.h5 /observables holds
// them; the steady-state check and steady.png read them back). No simulator types, so the figure
// pipeline can read them.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace dem::measure {

// One observable: a name (its H5MD group under /observables), a unit, and `width` numbers per sample
// (row-major: sample k's are values[k * width .. k * width + width)).
struct ObservableColumn {
  std::string name;
  std::string unit;
  std::size_t width = 1;
  std::vector<double> values;
};

// Every observable a run may record, in the order a sample holds them (measure/observables.hpp says what
// each is): the energy_* ones only in runs that keep an energy budget; surface_omega has one entry per
// ObservableSeries::surface_radii.
struct ObservableName {
  const char* name;
  const char* unit;
  bool energy_budget;
};
inline constexpr ObservableName kObservableNames[] = {
    {"ke_translational", "m g d", false}, {"ke_rotational", "m g d", false}, {"contacts", "1", false},
    {"overlap_mean", "d", false},         {"overlap_max", "d", false},       {"coordination", "1", false},
    {"drive_torque", "m g d", false},     {"omega_0", "sqrt(g/d)", false},   {"omega_0_moment", "m d^2", false},
    {"surface_omega", "sqrt(g/d)", false},
    {"energy_drive_work", "m g d", true}, {"energy_damping", "m g d", true}, {"energy_sliding", "m g d", true},
    {"energy_stiffness", "m g d", true},  {"energy_residual", "m g d", true}};

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// The recorded series: the step and time of every sample and one column per observable.
struct ObservableSeries {
  long every = 0;                    // steps between samples
  std::vector<long> step;
  std::vector<double> time;          // tau (the simulation's clock)
  std::vector<ObservableColumn> columns;
  std::vector<double> surface_radii; // d, of surface_omega's entries
  // The run's stages on the same clock (tau; NaN where not known, e.g. in a checkpoint): the disk starts
  // turning, the averaging starts (what came before is the discarded transient), the averaging ends.
  double drive_start_time = kUnknown, average_start_time = kUnknown, average_end_time = kUnknown;

  std::size_t samples() const { return step.size(); }
  const ObservableColumn* find(const std::string& name) const {
    for (const auto& c : columns)
      if (c.name == name) return &c;
    return nullptr;
  }
};

}  // namespace dem::measure
