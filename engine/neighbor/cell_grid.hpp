// Linked cells over the grains' bounding box (no periodicity: the cell is a closed cylinder).
// Cells are at least `cutoff` wide, so every pair closer than the cutoff sits in the same or in
// adjacent cells. Grains are binned with a counting sort, giving each cell a contiguous index range.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace dem {

class CellGrid {
 public:
  // Bins `x` into cells of edge >= cutoff covering the points' bounding box. The cell edge grows if
  // needed so that there are at most `max_cells_per_point` cells per point (a stray grain far away
  // must not allocate a huge grid).
  void build(const std::vector<Vec3>& x, double cutoff, double max_cells_per_point = 8.0);

  int nx() const { return n_[0]; }
  int ny() const { return n_[1]; }
  int nz() const { return n_[2]; }
  int cell_of(const Vec3& p) const;
  int index(int ix, int iy, int iz) const { return (iz * n_[1] + iy) * n_[0] + ix; }
  // Points in cell c are order()[start(c) .. start(c+1)), in ascending point index.
  std::uint32_t start(int c) const { return start_[static_cast<std::size_t>(c)]; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<int>& cell_of_point() const { return cell_of_point_; }

 private:
  Vec3 lo_;
  double inv_edge_[3] = {1, 1, 1};
  int n_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_, order_;
  std::vector<int> cell_of_point_;
};

}  // namespace dem
