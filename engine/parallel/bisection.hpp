// Recursive coordinate bisection: space cut into `parts` boxes by planes normal to x, y or z, each cut
// through the longest extent of its group's grains so that each side gets its share of the grains
// (Berger & Bokhari, IEEE Trans. Comput. 36, 570 (1987)). The outer boxes reach to infinity, so every
// point has an owner. In the split-bottom cell (wide and flat) the first cuts are vertical planes.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace dem {

struct Box {
  Vec3 lo, hi;  // components may be -inf / +inf
};

// Squared distance from a point to a box (0 inside), and between two boxes (0 if they touch).
double distance2(const Vec3& x, const Box& b);
double distance2(const Box& a, const Box& b);

class Bisection {
 public:
  Bisection();  // one part: all of space
  // Cuts for points with ids (ties in a coordinate are broken by id, so the cuts depend only on the set
  // of (point, id), not on its order).
  static Bisection fit(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& ids, int parts);

  int parts() const { return static_cast<int>(boxes_.size()); }
  const Box& box(int part) const { return boxes_[static_cast<std::size_t>(part)]; }
  // The part whose box holds x (a point on a cut plane belongs to the upper side).
  int owner(const Vec3& x) const;

 private:
  struct Node {
    int axis = -1;      // < 0: a leaf
    double cut = 0.0;
    int below = -1, above = -1;  // child nodes
    int part = 0;       // leaves
  };
  std::vector<Node> nodes_;
  std::vector<Box> boxes_;
};

}  // namespace dem
