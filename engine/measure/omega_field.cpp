#include "measure/omega_field.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/simulation.hpp"

namespace dem::measure {

OmegaField::OmegaField(OmegaGrid grid, long samples_per_block, double sample_interval)
    : grid_(grid),
      nr_(std::max(1, static_cast<int>(std::ceil(grid.r_max / grid.dr - 1e-9)))),
      nh_(std::max(1, static_cast<int>(std::ceil(grid.h_max / grid.dh - 1e-9)))),
      samples_per_block_(std::max(1L, samples_per_block)),
      sample_interval_(sample_interval),
      heights_(HeightProfileGrid{grid.r_max, grid.h_max, grid.z_bottom}) {
  const auto n_field = static_cast<std::size_t>(nr_) * static_cast<std::size_t>(nh_);
  field_.resize(n_field);
  surface_.resize(static_cast<std::size_t>(nr_));
  axial_.resize(static_cast<std::size_t>(nh_));
  torque_.resize(1);
  volume_.assign(n_field, 0.0);
  field_count_.assign(n_field, 0.0);
  surface_count_.assign(static_cast<std::size_t>(nr_), 0.0);
  axial_count_.assign(static_cast<std::size_t>(nh_), 0.0);
}

void OmegaField::observe(const Simulation& sim) {
  const ParticleStore& p = sim.all_particles();
  const double h_surface_layer = grid_.surface_height - grid_.surface_depth;
  for (std::size_t i = p.n_frozen; i < p.size(); ++i) {
    const Vec3& x = p.x[i];
    const Vec3& v = p.v[i];
    const double m = p.mass[i];
    const double r2 = x.x * x.x + x.y * x.y;
    const double r = std::sqrt(r2);
    const double lz = m * (x.x * v.y - x.y * v.x);  // (r x m v)_z
    const double mr2 = m * r2;
    const double h = x.z - grid_.z_bottom;
    const int ir = static_cast<int>(r / grid_.dr);
    const int ih = static_cast<int>(std::floor(h / grid_.dh));
    if (ir < nr_ && ih >= 0 && ih < nh_) {
      const auto b = static_cast<std::size_t>(ih) * static_cast<std::size_t>(nr_) + static_cast<std::size_t>(ir);
      field_.add(b, lz, mr2);
      volume_[b] += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
      field_count_[b] += 1.0;
    }
    if (h > h_surface_layer && ir < nr_) {
      surface_.add(static_cast<std::size_t>(ir), lz, mr2);
      surface_count_[static_cast<std::size_t>(ir)] += 1.0;
    }
    if (r < grid_.axis_radius && ih >= 0 && ih < nh_) {
      axial_.add(static_cast<std::size_t>(ih), lz, mr2);
      axial_count_[static_cast<std::size_t>(ih)] += 1.0;
    }
  }
  // Torque the grains exert on the rotating disk about +z (negative while it resists the drive; the
  // motor supplies its opposite).
  double tz = 0.0;
  for (std::size_t i = 0; i < p.n_frozen; ++i)
    if (p.family[i] == Family::frozen_rotating) tz += p.x[i].x * p.f[i].y - p.x[i].y * p.f[i].x + p.t[i].z;
  torque_.add(0, tz, 1.0);
  heights_.add_sample(p);

  for (auto* acc : {&field_, &surface_, &axial_, &torque_}) acc->end_sample();
  if (++samples_ % samples_per_block_ == 0)
    for (auto* acc : {&field_, &surface_, &axial_, &torque_}) acc->end_block();
}

OmegaField::State OmegaField::state() const {
  return {field_.state(), surface_.state(), axial_.state(), torque_.state(), volume_, field_count_, surface_count_,
          axial_count_, samples_, heights_.state()};
}

void OmegaField::restore(const State& s) {
  if (s.volume.size() != volume_.size() || s.field_count.size() != field_count_.size() ||
      s.surface_count.size() != surface_count_.size() || s.axial_count.size() != axial_count_.size())
    throw std::invalid_argument("OmegaField::restore: the state was taken on another grid");
  field_.restore(s.field);
  surface_.restore(s.surface);
  axial_.restore(s.axial);
  torque_.restore(s.torque);
  volume_ = s.volume, field_count_ = s.field_count, surface_count_ = s.surface_count, axial_count_ = s.axial_count;
  samples_ = s.samples;
  heights_.restore(s.heights);
}

OmegaResult OmegaField::result() const {
  // tau_int = g dt / 2: var(mean) = g var / n = 2 tau_int var / (n dt).
  const auto tau_int = [&](const std::vector<double>& g) {
    std::vector<double> t(g.size());
    for (std::size_t b = 0; b < g.size(); ++b) t[b] = 0.5 * g[b] * sample_interval_;
    return t;
  };
  OmegaResult out;
  out.samples = samples_;
  out.blocks = static_cast<long>(field_.blocks());
  // The last radial bin ends at the wall (r_max), not at a whole number of dr.
  for (int k = 0; k <= nr_; ++k) out.r_edges.push_back(std::min(k * grid_.dr, grid_.r_max));
  for (int k = 0; k <= nh_; ++k) out.h_edges.push_back(k * grid_.dh);
  const auto f = field_.result();
  out.sample_interval = sample_interval_;
  out.omega = f.mean;
  out.omega_err = f.error;
  out.omega_err_fixed = f.error_fixed;
  out.omega_tau_int = tau_int(f.inefficiency);
  out.omega_plateau = f.plateau;
  const double per_sample = samples_ > 0 ? 1.0 / static_cast<double>(samples_) : 0.0;
  out.count.resize(field_count_.size());
  out.packing_fraction.resize(field_count_.size());
  for (int ih = 0; ih < nh_; ++ih)
    for (int ir = 0; ir < nr_; ++ir) {
      const auto b = static_cast<std::size_t>(ih * nr_ + ir);
      const double r0 = out.r_edges[static_cast<std::size_t>(ir)], r1 = out.r_edges[static_cast<std::size_t>(ir) + 1];
      const double bin_volume = std::numbers::pi * (r1 * r1 - r0 * r0) * grid_.dh;
      out.count[b] = field_count_[b] * per_sample;
      out.packing_fraction[b] = volume_[b] * per_sample / bin_volume;
    }
  const auto s = surface_.result();
  out.surface_omega = s.mean;
  out.surface_err = s.error;
  out.surface_err_fixed = s.error_fixed;
  out.surface_tau_int = tau_int(s.inefficiency);
  out.surface_plateau = s.plateau;
  for (double c : surface_count_) out.surface_count.push_back(c * per_sample);
  const auto a = axial_.result();
  out.axial_omega = a.mean;
  out.axial_err = a.error;
  out.axial_err_fixed = a.error_fixed;
  out.axial_tau_int = tau_int(a.inefficiency);
  out.axial_plateau = a.plateau;
  for (double c : axial_count_) out.axial_count.push_back(c * per_sample);
  const auto t = torque_.result();
  out.surface_height = grid_.surface_height;
  out.drive_torque = t.mean[0];
  out.drive_torque_err = t.error[0];
  out.drive_torque_err_fixed = t.error_fixed[0];
  out.drive_torque_tau_int = tau_int(t.inefficiency)[0];
  out.drive_torque_plateau = t.plateau[0];
  out.heights = heights_.result();
  return out;
}

}  // namespace dem::measure
