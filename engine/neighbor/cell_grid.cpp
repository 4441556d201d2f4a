#include "neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {

void CellGrid::build(const std::vector<Vec3>& x, double cutoff, double max_cells_per_point) {
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  for (const auto& p : x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  if (x.empty()) lo = hi = {};
  lo_ = lo;
  const double extent[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  double edge = cutoff;
  const double max_cells = std::max(1.0, max_cells_per_point * static_cast<double>(x.size()));
  for (;;) {
    double cells = 1.0;
    for (int d = 0; d < 3; ++d) {
      n_[d] = std::max(1, static_cast<int>(std::floor(extent[d] / edge)));
      cells *= n_[d];
    }
    if (cells <= max_cells) break;
    edge *= 1.25;
  }
  for (int d = 0; d < 3; ++d) inv_edge_[d] = extent[d] > 0.0 ? n_[d] / extent[d] : 0.0;

  const std::size_t n_cells = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  start_.assign(n_cells + 1, 0);
  cell_of_point_.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int c = cell_of(x[i]);
    cell_of_point_[i] = c;
    ++start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start_[c + 1] += start_[c];
  order_.resize(x.size());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i)
    order_[fill[static_cast<std::size_t>(cell_of_point_[i])]++] = static_cast<std::uint32_t>(i);
}

int CellGrid::cell_of(const Vec3& p) const {
  const double rel[3] = {p.x - lo_.x, p.y - lo_.y, p.z - lo_.z};
  int ix[3];
  for (int d = 0; d < 3; ++d) ix[d] = std::clamp(static_cast<int>(rel[d] * inv_edge_[d]), 0, n_[d] - 1);
  return index(ix[0], ix[1], ix[2]);
}

}  // namespace dem
