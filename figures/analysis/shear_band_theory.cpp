#include "analysis/shear_band_theory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dem::analysis {

double fenistein_rc(double x) { return x <= 0.0 ? 1.0 : std::max(0.0, 1.0 - std::pow(x, 2.5)); }

double band_cost(const std::vector<double>& r, const std::vector<double>& z, double h) {
  double j = 0.0;
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double ds = std::hypot(r[i] - r[i - 1], z[i] - z[i - 1]);
    j += 0.5 * ds * ((h - z[i - 1]) * r[i - 1] * r[i - 1] + (h - z[i]) * r[i] * r[i]);
  }
  return j;
}

namespace {

// A band as nodes (t_i, x_i): t is the fixed grid coordinate, x the unknown. Open bands: t = z, x = r;
// domes: t = r (from R_s down to 0), x = z. Node 0 is the split, fixed.
struct Family {
  bool open;
  double h;
  std::vector<double> t;
  double r(std::size_t i, const std::vector<double>& x) const { return open ? x[i] : t[i]; }
  double z(std::size_t i, const std::vector<double>& x) const { return open ? t[i] : x[i]; }
  double weight(std::size_t i, const std::vector<double>& x) const {
    const double rr = r(i, x);
    return (h - z(i, x)) * rr * rr;
  }
  double dweight(std::size_t i, const std::vector<double>& x) const {  // d weight / d x_i
    return open ? 2.0 * (h - t[i]) * x[i] : -t[i] * t[i];
  }
  double cost(const std::vector<double>& x) const {
    double j = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i)
      j += 0.5 * std::hypot(t[i] - t[i - 1], x[i] - x[i - 1]) * (weight(i - 1, x) + weight(i, x));
    return j;
  }
  std::vector<double> gradient(const std::vector<double>& x) const {
    std::vector<double> g(x.size(), 0.0);
    for (std::size_t i = 1; i < t.size(); ++i) {
      const double dx = x[i] - x[i - 1], ds = std::hypot(t[i] - t[i - 1], dx);
      const double wsum = weight(i - 1, x) + weight(i, x);
      g[i] += 0.5 * (dx / ds) * wsum + 0.5 * ds * dweight(i, x);
      g[i - 1] += -0.5 * (dx / ds) * wsum + 0.5 * ds * dweight(i - 1, x);
    }
    g[0] = 0.0;  // the split is fixed
    return g;
  }
  // Keeps the band in the cell: r >= 0 for open bands, z <= h for domes.
  void project(std::vector<double>& x) const {
    x[0] = open ? 1.0 : 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) x[i] = open ? std::max(x[i], 0.0) : std::min(x[i], h);
  }
};

// Projected Newton: the Hessian is tridiagonal (each segment couples two nodes), built from three
// gradient differences (nodes perturbed in three interleaved sets), solved by the Thomas algorithm;
// backtracking keeps every step downhill.
std::vector<double> minimise(const Family& f, std::vector<double> x) {
  const std::size_t n = x.size();
  f.project(x);
  double j = f.cost(x);
  for (int it = 0; it < 200; ++it) {
    const std::vector<double> g = f.gradient(x);
    std::vector<double> lo(n, 0.0), di(n, 1.0), up(n, 0.0);
    const double eps = 1e-6;
    for (std::size_t colour = 0; colour < 3; ++colour) {
      std::vector<double> xp = x;
      for (std::size_t i = 1 + colour; i < n; i += 3) xp[i] += eps;
      const std::vector<double> gp = f.gradient(xp);
      for (std::size_t i = 1 + colour; i < n; i += 3) {
        di[i] = (gp[i] - g[i]) / eps;
        if (i + 1 < n) lo[i + 1] = (gp[i + 1] - g[i + 1]) / eps;  // d g_{i+1} / d x_i
        if (i >= 2) up[i - 1] = (gp[i - 1] - g[i - 1]) / eps;     // d g_{i-1} / d x_i
      }
    }
    // Keep the system positive definite enough (far from the minimum the Hessian may not be).
    for (std::size_t i = 1; i < n; ++i) di[i] = std::max(di[i], std::fabs(lo[i]) + std::fabs(up[i]) + 1e-12);
    // Thomas algorithm on rows 1..n-1 (row 0 is fixed: step 0).
    std::vector<double> c(n, 0.0), d(n, 0.0), step(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) {
      const double a = i > 1 ? lo[i] : 0.0;
      const double denom = di[i] - a * (i > 1 ? c[i - 1] : 0.0);
      c[i] = (i + 1 < n ? up[i] : 0.0) / denom;
      d[i] = (-g[i] - a * (i > 1 ? d[i - 1] : 0.0)) / denom;
    }
    for (std::size_t i = n - 1; i >= 1; --i) step[i] = d[i] - (i + 1 < n ? c[i] * step[i + 1] : 0.0);
    double scale = 1.0, j_new = j;
    std::vector<double> trial;
    for (int k = 0; k < 40; ++k, scale *= 0.5) {
      trial = x;
      for (std::size_t i = 1; i < n; ++i) trial[i] += scale * step[i];
      f.project(trial);
      j_new = f.cost(trial);
      if (j_new < j) break;
    }
    if (!(j_new < j)) break;  // no downhill step: converged
    const double gain = j - j_new;
    x = trial;
    j = j_new;
    if (gain < 1e-15 * std::max(j, 1e-300)) break;
  }
  return x;
}

BandPath to_path(const Family& f, const std::vector<double>& x) {
  BandPath p;
  for (std::size_t i = 0; i < x.size(); ++i) {
    p.r.push_back(f.r(i, x));
    p.z.push_back(f.z(i, x));
  }
  p.reaches_surface = f.open;
  p.end_r = p.r.back();
  p.end_z = p.z.back();
  p.cost = f.cost(x);
  return p;
}

}  // namespace

UngerPrediction unger_band(double h, int nodes) {
  UngerPrediction out;
  const std::size_t n = static_cast<std::size_t>(std::max(nodes, 8));
  // Open bands, from the small-H solution r = 1 - (h^2 - (h - z)^2)/2.
  Family open{true, h, std::vector<double>(n)};
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    open.t[i] = h * static_cast<double>(i) / static_cast<double>(n - 1);
    x[i] = std::max(0.05, 1.0 - 0.5 * (h * h - (h - open.t[i]) * (h - open.t[i])));
  }
  const std::vector<double> xo = minimise(open, x);
  // An open band whose top reached the axis is a dome in disguise: not an open band.
  if (xo.back() > 1e-3) {
    out.has_open = true;
    out.best_open = to_path(open, xo);
  }
  // Domes, from quarter ellipses of several heights; one that presses against the surface is an open
  // band in disguise.
  Family dome{false, h, std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    // Nodes denser near r = 1, where a dome rises steeply from the split.
    const double u = static_cast<double>(i) / static_cast<double>(n - 1);
    dome.t[i] = std::cos(0.5 * std::numbers::pi * u);
  }
  dome.t.back() = 0.0;
  for (const double top : {0.3, 0.5, 0.7, 0.9}) {
    std::vector<double> xd(n);
    for (std::size_t i = 0; i < n; ++i) xd[i] = top * h * std::sqrt(std::max(0.0, 1.0 - dome.t[i] * dome.t[i]));
    const std::vector<double> m = minimise(dome, xd);
    const double highest = *std::max_element(m.begin(), m.end());
    if (highest > h * (1.0 - 1e-3)) continue;
    const BandPath p = to_path(dome, m);
    if (!out.has_dome || p.cost < out.best_dome.cost) out.best_dome = p, out.has_dome = true;
  }
  if (out.has_open && (!out.has_dome || out.best_open.cost <= out.best_dome.cost)) out.best = out.best_open;
  else out.best = out.best_dome;
  out.rc_over_rs = out.best.reaches_surface ? out.best.end_r : 0.0;
  return out;
}

}  // namespace dem::analysis
