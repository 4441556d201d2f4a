#include "io/observables_file.hpp"

#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>

namespace dem::io {

namespace {

constexpr const char* kRoot = "/observables";
constexpr const char* kRadius = "/observables/surface_omega_radius";

const char* kTimes[] = {"drive_start_time", "average_start_time", "average_end_time"};
double* time_of(measure::ObservableSeries& s, int k) {
  double* t[] = {&s.drive_start_time, &s.average_start_time, &s.average_end_time};
  return t[k];
}

[[noreturn]] void broken(const H5File& f, const std::string& object, const std::string& what) {
  throw std::runtime_error(f.path().string() + ": '" + object + "' " + what);
}

}  // namespace

void write_observables(H5File& f, const measure::ObservableSeries& s) {
  f.create_group(kRoot);
  f.set_attribute(kRoot, "every", static_cast<std::int64_t>(s.every));
  measure::ObservableSeries copy = s;
  for (int k = 0; k < 3; ++k)
    if (std::isfinite(*time_of(copy, k))) f.set_attribute(kRoot, kTimes[k], *time_of(copy, k));
  const std::vector<std::int64_t> steps(s.step.begin(), s.step.end());
  std::string first;
  for (const auto& c : s.columns) {
    const std::string g = std::string(kRoot) + "/" + c.name;
    f.create_group(g);
    if (first.empty()) {
      f.write_int64s(g + "/step", steps);
      f.write_doubles(g + "/time", s.time);
      first = g;
    } else {
      f.hard_link(first + "/step", g + "/step");
      f.hard_link(first + "/time", g + "/time");
    }
    std::vector<std::size_t> dims{s.samples()};
    if (c.width != 1) dims.push_back(c.width);
    f.write_doubles(g + "/value", c.values, dims);
    f.set_attribute(g + "/value", "unit", c.unit);
  }
  f.write_doubles(kRadius, s.surface_radii);
  f.set_attribute(kRadius, "unit", "d");
}

bool has_observables(const H5File& f) { return f.exists(kRoot); }

measure::ObservableSeries read_observables(const H5File& f) {
  measure::ObservableSeries s;
  s.every = f.read_attribute_int64(kRoot, "every");
  if (s.every < 0) broken(f, kRoot, "has a negative 'every'");
  for (int k = 0; k < 3; ++k)
    if (f.has_attribute(kRoot, kTimes[k])) *time_of(s, k) = f.read_attribute_double(kRoot, kTimes[k]);
  f.dims_within_file(kRadius);
  s.surface_radii = f.read_doubles(kRadius).values;
  bool have_steps = false;
  for (const measure::ObservableName& n : measure::kObservableNames) {
    const std::string name = n.name;
    const std::string g = std::string(kRoot) + "/" + name;
    if (!f.exists(g)) continue;
    for (const char* part : {"/step", "/time", "/value"}) f.dims_within_file(g + part);
    if (!have_steps) {
      for (std::int64_t v : f.read_int64s(g + "/step").values) s.step.push_back(static_cast<long>(v));
      s.time = f.read_doubles(g + "/time").values;
      if (s.time.size() != s.step.size()) broken(f, g, "has step and time of different lengths");
      for (std::size_t k = 0; k < s.step.size(); ++k) {
        if (!std::isfinite(s.time[k])) broken(f, g + "/time", "holds a non-finite time");
        if (s.step[k] < 0 || (k > 0 && s.step[k] <= s.step[k - 1])) broken(f, g + "/step", "is not ascending from 0");
      }
      have_steps = true;
    }
    const H5Array<double> v = f.read_doubles(g + "/value");
    measure::ObservableColumn c{name, f.read_attribute_string(g + "/value", "unit"), v.dims.size() == 2 ? v.dims[1] : 1, v.values};
    if (v.dims.empty() || v.dims[0] != s.step.size() || v.dims.size() > 2) broken(f, g + "/value", "does not hold one row per step");
    if (name == "surface_omega" && c.width != s.surface_radii.size())
      broken(f, g + "/value", "has not one column per radius of " + std::string(kRadius));
    s.columns.push_back(std::move(c));
  }
  return s;
}

}  // namespace dem::io
