// Numbers in the JSON files the apps write and read back (analysis.json, ensembles, fits): JSON has no
// NaN, so a missing value is written as null and read back as NaN.
#pragma once

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace dem::app {

inline nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

inline double number_or_nan(const nlohmann::json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// Element k of a list (NaN past its end or where it is null).
inline double number_at(const nlohmann::json& list, std::size_t k) {
  return k < list.size() ? number_or_nan(list[k]) : std::numeric_limits<double>::quiet_NaN();
}

inline std::vector<double> numbers_of(const nlohmann::json& list) {
  std::vector<double> out;
  for (const auto& v : list) out.push_back(number_or_nan(v));
  return out;
}

inline nlohmann::json list_of(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const double x : values) out.push_back(finite_or_null(x));
  return out;
}

}  // namespace dem::app
