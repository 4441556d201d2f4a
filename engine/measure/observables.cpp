#include "measure/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "neighbor/cell_grid.hpp"
#include "particles/particle_store.hpp"
#include "sim/energy_budget.hpp"
#include "sim/simulation.hpp"

namespace dem::measure {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ContactTally {
  double contacts = 0.0, mobile_mobile = 0.0, mobile_frozen = 0.0;
  double overlap_sum = 0.0, overlap_max = 0.0;
};

// Every touching pair with at least one mobile grain, found on a cell grid of edge 2 r_max.
ContactTally tally_contacts(const ParticleStore& p) {
  ContactTally t;
  const std::size_t n = p.n_local();
  if (n < 2) return t;
  CellGrid grid;
  grid.build(p.x, 2.0 * p.max_radius());  // ghosts, if any, are binned and skipped below
  const auto& cell = grid.cell_of_point();
  for (std::size_t i = 0; i < n; ++i) {
    const int c = cell[i];
    const int ix = c % grid.nx(), iy = (c / grid.nx()) % grid.ny(), iz = c / (grid.nx() * grid.ny());
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int jx = ix + dx, jy = iy + dy, jz = iz + dz;
          if (jx < 0 || jy < 0 || jz < 0 || jx >= grid.nx() || jy >= grid.ny() || jz >= grid.nz()) continue;
          const int cj = grid.index(jx, jy, jz);
          for (std::uint32_t k = grid.start(cj); k < grid.start(cj + 1); ++k) {
            const std::size_t j = grid.order()[k];
            if (j <= i || j >= n) continue;
            const bool frozen_i = i < p.n_frozen, frozen_j = j < p.n_frozen;
            if (frozen_i && frozen_j) continue;
            const double reach = p.radius[i] + p.radius[j];
            const double dist = norm(p.x[i] - p.x[j]);
            if (!(dist < reach)) continue;
            const double ratio = (reach - dist) / reach;  // delta / d, d = (d_i + d_j) / 2 = r_i + r_j
            t.contacts += 1.0;
            (frozen_i || frozen_j ? t.mobile_frozen : t.mobile_mobile) += 1.0;
            t.overlap_sum += ratio;
            t.overlap_max = std::max(t.overlap_max, ratio);
          }
        }
  }
  return t;
}

double ratio_or_nan(double num, double den) { return den > 0.0 ? num / den : kNaN; }

}  // namespace

std::vector<ObservableColumn> observable_columns(const ObservableGeometry& g, bool with_energy) {
  std::vector<ObservableColumn> c;
  for (const ObservableName& n : kObservableNames)
    if (with_energy || !n.energy_budget)
      c.push_back({n.name, n.unit, std::string(n.name) == "surface_omega" ? g.surface_radii.size() : 1, {}});
  return c;
}

std::vector<double> sample_observables(const ParticleStore& p, const ObservableGeometry& g, const EnergyBudget* energy) {
  double ke_t = 0.0, ke_r = 0.0;
  double lz0 = 0.0, mr20 = 0.0;
  std::vector<double> lz(g.surface_radii.size(), 0.0), mr2(g.surface_radii.size(), 0.0);
  const double h_layer = g.surface_height - g.surface_depth;
  const std::size_t n = p.n_local();
  for (std::size_t i = p.n_frozen; i < n; ++i) {
    const Vec3& x = p.x[i];
    const Vec3& v = p.v[i];
    const double m = p.mass[i];
    ke_t += 0.5 * m * dot(v, v);
    ke_r += 0.5 * grain_inertia(m, 2.0 * p.radius[i]) * dot(p.w[i], p.w[i]);
    if (!(x.z - g.z_bottom > h_layer)) continue;
    const double r2 = x.x * x.x + x.y * x.y;
    const double r = std::sqrt(r2);
    const double l = m * (x.x * v.y - x.y * v.x);  // (r x m v)_z
    if (r < g.axis_radius) lz0 += l, mr20 += m * r2;
    for (std::size_t k = 0; k < g.surface_radii.size(); ++k)
      if (std::fabs(r - g.surface_radii[k]) < g.surface_window) lz[k] += l, mr2[k] += m * r2;
  }
  double torque = 0.0;
  for (std::size_t i = 0; i < p.n_frozen; ++i)
    if (p.family[i] == Family::frozen_rotating) torque += p.x[i].x * p.f[i].y - p.x[i].y * p.f[i].x + p.t[i].z;
  const ContactTally c = tally_contacts(p);
  const double mobile = static_cast<double>(n - p.n_frozen);
  std::vector<double> out = {ke_t,
                             ke_r,
                             c.contacts,
                             ratio_or_nan(c.overlap_sum, c.contacts),
                             c.overlap_max,
                             ratio_or_nan(2.0 * c.mobile_mobile + c.mobile_frozen, mobile),
                             torque,
                             ratio_or_nan(lz0, mr20),
                             mr20};
  for (std::size_t k = 0; k < lz.size(); ++k) out.push_back(ratio_or_nan(lz[k], mr2[k]));
  if (energy) {
    out.insert(out.end(), {energy->drive_work, energy->damping, energy->sliding, energy->stiffness, energy->residual()});
  }
  return out;
}

ObservableRecorder::ObservableRecorder(ObservableGeometry geometry, long every, bool with_energy)
    : geometry_(std::move(geometry)), with_energy_(with_energy) {
  series_.every = every;
  series_.columns = observable_columns(geometry_, with_energy_);
  series_.surface_radii = geometry_.surface_radii;
}

void ObservableRecorder::observe(const Simulation& sim) {
  const EnergyBudget* energy = with_energy_ ? sim.energy_budget() : nullptr;
  if (with_energy_ && !energy) throw std::logic_error("ObservableRecorder: the run keeps no energy budget");
  const std::vector<double> v = sample_observables(sim.all_particles(), geometry_, energy);
  std::size_t at = 0;
  for (auto& c : series_.columns) {
    c.values.insert(c.values.end(), v.begin() + static_cast<std::ptrdiff_t>(at), v.begin() + static_cast<std::ptrdiff_t>(at + c.width));
    at += c.width;
  }
  series_.step.push_back(sim.step());
  series_.time.push_back(sim.time());
}

void ObservableRecorder::restore(ObservableSeries s) {
  bool same = s.every == series_.every && s.columns.size() == series_.columns.size() && s.surface_radii == series_.surface_radii &&
              s.time.size() == s.step.size();
  for (std::size_t k = 0; same && k < s.columns.size(); ++k)
    same = s.columns[k].name == series_.columns[k].name && s.columns[k].width == series_.columns[k].width &&
           s.columns[k].values.size() == s.step.size() * s.columns[k].width;
  if (!same) throw std::invalid_argument("the checkpoint's observables do not match this run's (interval, columns or radii)");
  series_ = std::move(s);
}

}  // namespace dem::measure
