// The geometry behind the communication model of bench/README.md: how many grains each process owns
// and holds as ghosts, and how many neighbours it exchanges with, when the recursive bisection of
// engine/parallel/bisection.hpp cuts a split-bottom cell among P processes. Grains are random points at
// the settled number density (packing fraction 0.60, d = 1) filling the cylinder to height H over one
// layer of bottom grains; ghosts are counted as Domain::add_ghosts selects them (centre within `reach`
// of another subdomain). No MPI: it evaluates the decomposition the way every process does.
//
//   bench_decomposition [R_s] [H/R_s] [reach] [P ...]      e.g. bench_decomposition 29.2 1.1 1.2 2 64 256
// Prints one JSON object per P.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <numeric>
#include <vector>

#include "core/rng.hpp"
#include "parallel/bisection.hpp"

int main(int argc, char** argv) {
  using namespace dem;
  const double rs = argc > 1 ? std::atof(argv[1]) : 29.2;
  const double h_over_rs = argc > 2 ? std::atof(argv[2]) : 1.1;
  const double reach = argc > 3 ? std::atof(argv[3]) : 1.2;
  std::vector<int> parts;
  for (int k = 4; k < argc; ++k) parts.push_back(std::atoi(argv[k]));
  if (parts.empty()) parts = {1, 2, 4, 16, 64, 256};

  const double r_out = 1.3018 * rs, height = h_over_rs * rs;
  const double density = 0.60 / (std::numbers::pi / 6.0);  // grains per d^3
  const auto n_mobile = static_cast<std::size_t>(density * std::numbers::pi * r_out * r_out * height);
  const auto n_bottom = static_cast<std::size_t>(std::numbers::pi * r_out * r_out / 0.9);  // one layer
  Rng rng(1);
  std::vector<Vec3> x;
  x.reserve(n_mobile + n_bottom);
  auto in_disk = [&](double z0, double z1) {
    for (;;) {
      const Vec3 p{rng.uniform(-r_out, r_out), rng.uniform(-r_out, r_out), rng.uniform(z0, z1)};
      if (p.x * p.x + p.y * p.y < (r_out - 0.5) * (r_out - 0.5)) return p;
    }
  };
  for (std::size_t i = 0; i < n_bottom; ++i) x.push_back(in_disk(-0.5, -0.5));
  for (std::size_t i = 0; i < n_mobile; ++i) x.push_back(in_disk(0.5, height));
  std::vector<std::uint32_t> id(x.size());
  std::iota(id.begin(), id.end(), 0u);

  for (const int p : parts) {
    const Bisection b = Bisection::fit(x, id, p);
    std::vector<std::size_t> local(static_cast<std::size_t>(p), 0), ghosts(static_cast<std::size_t>(p), 0);
    std::vector<int> owner(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) owner[i] = b.owner(x[i]);
    for (std::size_t i = 0; i < x.size(); ++i) ++local[static_cast<std::size_t>(owner[i])];
    // Neighbours: subdomains within reach of each other.
    std::vector<std::vector<int>> near(static_cast<std::size_t>(p));
    for (int a = 0; a < p; ++a)
      for (int c = 0; c < p; ++c)
        if (a != c && distance2(b.box(a), b.box(c)) < reach * reach) near[static_cast<std::size_t>(a)].push_back(c);
    for (std::size_t i = 0; i < x.size(); ++i)
      for (const int c : near[static_cast<std::size_t>(owner[i])])
        if (distance2(x[i], b.box(c)) < reach * reach) ++ghosts[static_cast<std::size_t>(c)];
    auto mean = [](const auto& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); };
    std::vector<std::size_t> n_near(static_cast<std::size_t>(p));
    for (int a = 0; a < p; ++a) n_near[static_cast<std::size_t>(a)] = near[static_cast<std::size_t>(a)].size();
    // The slowest process sets the pace: report the maxima with the means.
    std::size_t worst = 0;
    for (int a = 1; a < p; ++a)
      if (local[static_cast<std::size_t>(a)] + ghosts[static_cast<std::size_t>(a)] >
          local[worst] + ghosts[worst]) worst = static_cast<std::size_t>(a);
    std::printf("{\"split_radius\":%g,\"fill_height\":%g,\"reach\":%g,\"parts\":%d,\"grains\":%zu,\"local_mean\":%.1f,"
                "\"local_max\":%zu,\"ghosts_mean\":%.1f,\"ghosts_max\":%zu,\"busiest_local\":%zu,\"busiest_ghosts\":%zu,"
                "\"neighbours_mean\":%.2f,\"neighbours_max\":%zu}\n",
                rs, height, reach, p, x.size(), mean(local), *std::max_element(local.begin(), local.end()), mean(ghosts),
                *std::max_element(ghosts.begin(), ghosts.end()), local[worst], ghosts[worst], mean(n_near),
                *std::max_element(n_near.begin(), n_near.end()));
  }
  return 0;
}
