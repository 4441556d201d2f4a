#include "measure/height_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace dem::measure {

HeightProfile::HeightProfile(HeightProfileGrid grid)
    : grid_(grid),
      n_phi_(std::max(1, static_cast<int>(std::ceil(grid.h_max / grid.phi_dh - 1e-9)))),
      n_density_(std::max(1, static_cast<int>(std::ceil((grid.density_hi - grid.density_lo) / grid.density_dh - 1e-9)))) {
  volume_.assign(static_cast<std::size_t>(n_phi_), 0.0);
  centres_.assign(static_cast<std::size_t>(n_density_), 0.0);
}

void HeightProfile::add_sample(const ParticleStore& p) {
  const double r_count = grid_.r_max - grid_.density_wall_gap;
  const double dh = grid_.phi_dh;
  for (std::size_t i = p.n_frozen; i < p.size(); ++i) {
    const double h = p.x[i].z - grid_.z_bottom, R = p.radius[i];
    // The sphere's volume between heights: pi (R^2 u - u^3 / 3) with u = height - h, |u| <= R.
    const auto cap = [&](double u) { u = std::clamp(u, -R, R); return std::numbers::pi * (R * R * u - u * u * u / 3.0); };
    const int k0 = std::max(0, static_cast<int>(std::floor((h - R) / dh)));
    const int k1 = std::min(n_phi_ - 1, static_cast<int>(std::floor((h + R) / dh)));
    for (int k = k0; k <= k1; ++k) volume_[static_cast<std::size_t>(k)] += cap((k + 1) * dh - h) - cap(k * dh - h);
    const double r2 = p.x[i].x * p.x[i].x + p.x[i].y * p.x[i].y;
    const int m = static_cast<int>(std::floor((h - grid_.density_lo) / grid_.density_dh));
    if (r2 < r_count * r_count && m >= 0 && m < n_density_) centres_[static_cast<std::size_t>(m)] += 1.0;
  }
  ++samples_;
}

void HeightProfile::restore(const State& s) {
  if (s.volume.size() != volume_.size() || s.centres.size() != centres_.size())
    throw std::invalid_argument("HeightProfile::restore: the state was taken on another grid");
  volume_ = s.volume;
  centres_ = s.centres;
  samples_ = s.samples;
}

HeightProfileResult HeightProfile::result() const {
  HeightProfileResult out;
  const double per = samples_ > 0 ? 1.0 / static_cast<double>(samples_) : 0.0;
  const double area = std::numbers::pi * grid_.r_max * grid_.r_max;
  for (int k = 0; k <= n_phi_; ++k) out.phi_edges.push_back(k * grid_.phi_dh);
  for (double v : volume_) out.phi.push_back(v * per / (area * grid_.phi_dh));
  const double r_count = grid_.r_max - grid_.density_wall_gap;
  const double slab = std::numbers::pi * r_count * r_count * grid_.density_dh;
  for (int m = 0; m <= n_density_; ++m) out.density_edges.push_back(grid_.density_lo + m * grid_.density_dh);
  for (double c : centres_) out.density.push_back(c * per / slab);
  out.free_surface_height = free_surface_height(out.phi_edges, out.phi, &out.bulk_fraction);
  return out;
}

double free_surface_height(const std::vector<double>& edges, const std::vector<double>& phi, double* bulk) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (bulk) *bulk = nan;
  std::size_t top = phi.size();
  while (top > 0 && !(phi[top - 1] > 0.0)) --top;  // slices [0, top) hold grain volume
  if (top == 0) return nan;
  const double h_top = edges[top];
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < top; ++k) {
    const double c = 0.5 * (edges[k] + edges[k + 1]);
    if (c >= 0.25 * h_top && c <= 0.75 * h_top) sum += phi[k], ++n;
  }
  if (n == 0) return nan;
  const double half = 0.5 * sum / n;
  if (bulk) *bulk = sum / n;
  // From the top down, the first slice at or above half; interpolate between slice centres.
  for (std::size_t k = top; k-- > 0;) {
    if (phi[k] < half) continue;
    if (k + 1 >= phi.size()) return edges[k + 1];
    const double c0 = 0.5 * (edges[k] + edges[k + 1]), c1 = 0.5 * (edges[k + 1] + edges[k + 2]);
    return c0 + (phi[k] - half) / (phi[k] - phi[k + 1]) * (c1 - c0);
  }
  return nan;
}

}  // namespace dem::measure
