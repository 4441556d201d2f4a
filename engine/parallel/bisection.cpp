#include "parallel/bisection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace dem {

namespace {
double component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }
void set_component(Vec3& v, int axis, double value) { (axis == 0 ? v.x : axis == 1 ? v.y : v.z) = value; }
double gap(double lo, double hi, double x) { return x < lo ? lo - x : x > hi ? x - hi : 0.0; }
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

double distance2(const Vec3& x, const Box& b) {
  const double dx = gap(b.lo.x, b.hi.x, x.x), dy = gap(b.lo.y, b.hi.y, x.y), dz = gap(b.lo.z, b.hi.z, x.z);
  return dx * dx + dy * dy + dz * dz;
}

double distance2(const Box& a, const Box& b) {
  auto sep = [](double alo, double ahi, double blo, double bhi) {
    return blo > ahi ? blo - ahi : alo > bhi ? alo - bhi : 0.0;
  };
  const double dx = sep(a.lo.x, a.hi.x, b.lo.x, b.hi.x), dy = sep(a.lo.y, a.hi.y, b.lo.y, b.hi.y),
               dz = sep(a.lo.z, a.hi.z, b.lo.z, b.hi.z);
  return dx * dx + dy * dy + dz * dz;
}

Bisection::Bisection() : nodes_(1), boxes_{Box{{-kInf, -kInf, -kInf}, {kInf, kInf, kInf}}} {}

Bisection Bisection::fit(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& ids, int parts) {
  if (parts < 1) throw std::invalid_argument("Bisection::fit: need at least one part");
  if (points.size() != ids.size()) throw std::invalid_argument("Bisection::fit: points and ids differ in size");
  Bisection b;
  b.nodes_.clear();
  b.boxes_.assign(static_cast<std::size_t>(parts), Box{});
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);

  // Splits order[begin, end) among parts [first_part, first_part + n_parts) within `box`; returns the node.
  auto split = [&](auto&& self, std::size_t begin, std::size_t end, int first_part, int n_parts, Box box) -> int {
    const int node = static_cast<int>(b.nodes_.size());
    b.nodes_.push_back({});
    if (n_parts == 1) {
      b.nodes_[static_cast<std::size_t>(node)].part = first_part;
      b.boxes_[static_cast<std::size_t>(first_part)] = box;
      return node;
    }
    // The longest extent of this group's points (of the box's finite extent if it has none).
    Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    for (std::size_t k = begin; k < end; ++k) {
      const Vec3& x = points[order[k]];
      lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
      hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (component(hi, a) - component(lo, a) > component(hi, axis) - component(lo, axis)) axis = a;
    const int below_parts = n_parts / 2;
    const std::size_t n = end - begin;
    // The share of the lower side, rounded to whole grains; ties in the coordinate go by id.
    const std::size_t k_cut = (n * static_cast<std::size_t>(below_parts) + static_cast<std::size_t>(n_parts) / 2) /
                              static_cast<std::size_t>(n_parts);
    std::sort(order.begin() + static_cast<long>(begin), order.begin() + static_cast<long>(end),
              [&](std::uint32_t i, std::uint32_t j) {
                const double ci = component(points[i], axis), cj = component(points[j], axis);
                return ci < cj || (ci == cj && ids[i] < ids[j]);
              });
    double cut;
    if (n == 0) {
      // No grains to share: any plane through the box will do, as long as it is inside it (a cut
      // outside would turn a child box inside out, and box distances would stop being symmetric).
      cut = std::clamp(0.0, component(box.lo, axis), component(box.hi, axis));
    } else if (k_cut == 0) {
      cut = component(points[order[begin]], axis);
    } else if (k_cut >= n) {
      cut = std::nextafter(component(points[order[end - 1]], axis), kInf);
    } else {
      cut = 0.5 * (component(points[order[begin + k_cut - 1]], axis) + component(points[order[begin + k_cut]], axis));
    }
    // Points exactly on the cut go above (owner() decides the same way).
    std::size_t mid = begin;
    while (mid < end && component(points[order[mid]], axis) < cut) ++mid;
    Box below = box, above = box;
    set_component(below.hi, axis, cut);
    set_component(above.lo, axis, cut);
    const int lower = self(self, begin, mid, first_part, below_parts, below);
    const int upper = self(self, mid, end, first_part + below_parts, n_parts - below_parts, above);
    Node& me = b.nodes_[static_cast<std::size_t>(node)];
    me.axis = axis;
    me.cut = cut;
    me.below = lower;
    me.above = upper;
    return node;
  };
  split(split, 0, points.size(), 0, parts, Box{{-kInf, -kInf, -kInf}, {kInf, kInf, kInf}});
  return b;
}

int Bisection::owner(const Vec3& x) const {
  int node = 0;
  while (nodes_[static_cast<std::size_t>(node)].axis >= 0) {
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    node = component(x, n.axis) < n.cut ? n.below : n.above;
  }
  return nodes_[static_cast<std::size_t>(node)].part;
}

}  // namespace dem
