// How open a layer of grains is, seen from above: the clearance of a point of the plane is its
// horizontal distance to the nearest layer centre. A grain of diameter d can reach the layer's
// mid-plane only where the clearance is >= d, and where it is c < d it sits at least sqrt(d^2 - c^2)
// above it (touching the nearest centre): the largest clearance bounds how deep any grain can sink.
// Evaluated on a square grid of points over the annulus r_min <= r <= r_max (r_min = 0: the disk).
#pragma once

#include <cstddef>
#include <vector>

#include "core/vec3.hpp"

namespace dem::scene {

class ClearanceGrid {
 public:
  // Points of spacing `step` over r_min <= r <= r_max; clearances measured up to `horizon` (farther
  // points read `horizon`).
  ClearanceGrid(double r_min, double r_max, double step, double horizon);
  void add_centre(double x, double y);   // lowers the clearances within the horizon
  double largest() const;                // the largest clearance over the points
  std::size_t largest_at() const;        // the point that has it
  double x(std::size_t k) const { return px_[k]; }
  double y(std::size_t k) const { return py_[k]; }
  double mean() const;

 private:
  double step_, horizon_;
  int n_;                                // points per side: indices -n .. n
  std::vector<double> px_, py_, c_;
  std::vector<int> index_;               // (2n+1)^2 grid cell -> point, or -1 outside the disk
};

struct LayerRoughness {
  std::size_t grains = 0;
  double per_area = 0.0;           // grains per d^2 of the disk r <= r_max
  double largest_clearance = 0.0;  // d (grid step accuracy)
  double mean_clearance = 0.0;     // d
  double mean_height = 0.0;        // mean centre height, d
  double height_spread = 0.0;      // s.d. of the centre heights, d
};

// The roughness of the layer of `centres` over the disk r <= r_max, clearances on a grid of `step`.
LayerRoughness layer_roughness(const std::vector<Vec3>& centres, double r_max, double step = 0.02);

}  // namespace dem::scene
