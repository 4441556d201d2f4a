// A run's time series in HDF5, in H5MD 1.1's /observables layout (one group per observable):
//   /observables                       attrs every (steps between samples), drive_start_time,
//                                      average_start_time, average_end_time (tau; absent where unknown)
//   /observables/<name>/step           int64 [T]    (hard links to the first observable's step and time)
//   /observables/<name>/time           float64 [T], tau
//   /observables/<name>/value          float64 [T] or [T][k], attr unit
//   /observables/surface_omega_radius  float64 [k], d: where surface_omega's k entries are sampled
// The names, their meaning and units: measure/observables.hpp. Used by run files and checkpoints alike.
#pragma once

#include "io/h5_file.hpp"
#include <string>

#include "measure/observable_series.hpp"

namespace dem::io {

void write_observables(H5File& f, const measure::ObservableSeries& s);
bool has_observables(const H5File& f);
// Throws std::runtime_error naming the object when the layout is broken (lengths, steps not ascending,
// a non-finite time).
measure::ObservableSeries read_observables(const H5File& f);

}  // namespace dem::io
