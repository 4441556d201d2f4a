// The Pareto front of (cost, loss) points: those no other point beats on both, the best accuracy any
// budget buys. Numerics only.
#pragma once

#include <cstddef>
#include <vector>

namespace dem::analysis {

// Indices of the points on the lower-left front, in ascending cost: a point is on it unless another has
// cost <= and loss < (or cost < and loss <=). Points with a non-finite cost or loss are left out.
std::vector<std::size_t> pareto_front(const std::vector<double>& cost, const std::vector<double>& loss);

}  // namespace dem::analysis
