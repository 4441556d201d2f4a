#include "scene/layer_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dem::scene {

ClearanceGrid::ClearanceGrid(double r_min, double r_max, double step, double horizon)
    : step_(step), horizon_(horizon), n_(static_cast<int>(std::floor(r_max / step))) {
  const int side = 2 * n_ + 1;
  index_.assign(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), -1);
  for (int j = -n_; j <= n_; ++j)
    for (int i = -n_; i <= n_; ++i) {
      const double x = i * step, y = j * step;
      const double r2 = x * x + y * y;
      if (r2 > r_max * r_max || r2 < r_min * r_min) continue;
      index_[static_cast<std::size_t>(j + n_) * static_cast<std::size_t>(side) + static_cast<std::size_t>(i + n_)] =
          static_cast<int>(px_.size());
      px_.push_back(x);
      py_.push_back(y);
    }
  c_.assign(px_.size(), horizon);
}

void ClearanceGrid::add_centre(double x, double y) {
  const int side = 2 * n_ + 1;
  const int reach = static_cast<int>(std::ceil(horizon_ / step_));
  const int ci = static_cast<int>(std::lround(x / step_)), cj = static_cast<int>(std::lround(y / step_));
  for (int j = std::max(-n_, cj - reach); j <= std::min(n_, cj + reach); ++j)
    for (int i = std::max(-n_, ci - reach); i <= std::min(n_, ci + reach); ++i) {
      const int k = index_[static_cast<std::size_t>(j + n_) * static_cast<std::size_t>(side) + static_cast<std::size_t>(i + n_)];
      if (k < 0) continue;
      const auto u = static_cast<std::size_t>(k);
      c_[u] = std::min(c_[u], std::hypot(px_[u] - x, py_[u] - y));
    }
}

std::size_t ClearanceGrid::largest_at() const {
  return static_cast<std::size_t>(std::max_element(c_.begin(), c_.end()) - c_.begin());
}

double ClearanceGrid::largest() const { return c_.empty() ? 0.0 : c_[largest_at()]; }

double ClearanceGrid::mean() const {
  double s = 0.0;
  for (double c : c_) s += c;
  return c_.empty() ? 0.0 : s / static_cast<double>(c_.size());
}

LayerRoughness layer_roughness(const std::vector<Vec3>& centres, double r_max, double step) {
  LayerRoughness out;
  out.grains = centres.size();
  out.per_area = static_cast<double>(centres.size()) / (std::numbers::pi * r_max * r_max);
  ClearanceGrid grid(0.0, r_max, step, 3.0);
  double sz = 0.0;
  for (const Vec3& c : centres) {
    grid.add_centre(c.x, c.y);
    sz += c.z;
  }
  out.largest_clearance = grid.largest();
  out.mean_clearance = grid.mean();
  if (!centres.empty()) {
    out.mean_height = sz / static_cast<double>(centres.size());
    double v = 0.0;
    for (const Vec3& c : centres) v += (c.z - out.mean_height) * (c.z - out.mean_height);
    out.height_spread = std::sqrt(v / static_cast<double>(centres.size()));
  }
  return out;
}

}  // namespace dem::scene
