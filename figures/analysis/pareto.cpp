#include "analysis/pareto.hpp"

#include <algorithm>
#include <cmath>

namespace dem::analysis {

std::vector<std::size_t> pareto_front(const std::vector<double>& cost, const std::vector<double>& loss) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < cost.size() && i < loss.size(); ++i)
    if (std::isfinite(cost[i]) && std::isfinite(loss[i])) idx.push_back(i);
  // Ascending cost, ties by ascending loss: a point joins the front if its loss beats every cheaper one's.
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return cost[a] < cost[b] || (cost[a] == cost[b] && loss[a] < loss[b]); });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (const std::size_t i : idx)
    if (loss[i] < best) front.push_back(i), best = loss[i];
  return front;
}

}  // namespace dem::analysis
