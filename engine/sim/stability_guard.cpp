#include "sim/stability_guard.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.hpp"

namespace dem {

double StabilityGuard::contact_time(const contact::ContactParams& c, double v, double m_eff, double d) {
  if (c.normal_law == "hooke") return std::numbers::pi * std::sqrt(m_eff / c.k_n);
  v = std::max(v, 1e-3);
  const double delta_max = std::pow(5.0 * m_eff * v * v * std::sqrt(d) / (4.0 * c.k_n), 0.4);
  return 2.9432 * delta_max / v;
}

void StabilityGuard::fail(const std::string& what, const ParticleStore& p, long step, double dt,
                          std::size_t a, std::optional<std::size_t> b, double speed) const {
  std::ostringstream os;
  os.precision(6);
  os << "run became unstable at step " << step << " (t = " << step * dt << " tau): " << what << "\n";
  auto describe = [&](std::size_t i) {
    os << "  grain id " << p.id[i] << (is_frozen(p.family[i]) ? " (frozen)" : "") << ": x = (" << p.x[i].x
       << ", " << p.x[i].y << ", " << p.x[i].z << "), v = (" << p.v[i].x << ", " << p.v[i].y << ", "
       << p.v[i].z << "), d = " << 2 * p.radius[i] << "\n";
  };
  describe(a);
  if (b) describe(*b);
  if (const auto ground = ground_at_split(p, a, b)) {
    os << "  grain ground at the split between rotating and resting bottom grains: grain id " << p.id[*ground]
       << (p.x[*ground].z < params_.bottom_top ? " has sunk below the bottom layer's top (z = " : " touches both (z = ")
       << p.x[*ground].z << "). The bottom has a hole a grain fits into at r = R_s; a smaller time step will not "
       << "help: close the bottom's holes (geometry.bottom = \"rings\", or \"random\" with its holes filled)";
    throw StabilityError(os.str());
  }
  // Suggest a step resolving the fastest impact seen with ~50 steps per contact (and at least halving).
  const double v = std::isfinite(speed) && speed > 0 ? speed : 1.0;
  const double tc = contact_time(contact_, v, 0.5, 1.0);
  const double suggest = std::min(0.5 * dt, tc / 50.0);
  os << "  dt = " << dt << "; a Hertz contact at v = " << v << " d/tau lasts about " << tc
     << " tau: try dt <= " << suggest << " (or check the initial overlaps and stiffness)";
  throw StabilityError(os.str());
}

std::optional<std::size_t> StabilityGuard::ground_at_split(const ParticleStore& p, std::size_t a,
                                                           std::optional<std::size_t> b) const {
  for (const std::optional<std::size_t> c : {std::optional<std::size_t>(a), b}) {
    if (!c || *c >= p.size() || is_frozen(p.family[*c])) continue;
    const std::size_t i = *c;
    if (p.x[i].z < params_.bottom_top) return i;
    bool rotating = false, resting = false;
    for (std::size_t j = 0; j < p.n_frozen; ++j) {
      const double reach = p.radius[i] + p.radius[j];
      const Vec3 dx = p.x[i] - p.x[j];
      if (dot(dx, dx) >= reach * reach) continue;
      (p.family[j] == Family::frozen_rotating ? rotating : resting) = true;
    }
    if (rotating && resting) return i;
  }
  return std::nullopt;
}

void StabilityGuard::check_step(const ParticleStore& p, long step, double dt, const integrate::SpeedReport& speed,
                                const ContactStats& contacts) const {
  const double vmax = params_.max_speed;
  if (!(speed.max_v2 <= vmax * vmax)) {
    const double v = std::sqrt(speed.max_v2);
    fail(std::isfinite(v) ? "grain speed " + std::to_string(v) + " d/tau exceeds the limit " + std::to_string(vmax) +
                                " (guard.max_speed: if grains this fast are physical here, as in a tall pour or a fast "
                                "drive, raise it)"
                          : std::string("non-finite velocity (NaN or Inf)"),
         p, step, dt, speed.index, std::nullopt, v);
  }
  if (!(contacts.max_overlap_ratio <= params_.max_overlap_ratio)) {
    std::ostringstream what;
    what << "overlap " << contacts.max_overlap_ratio * 100 << "% of d exceeds the limit "
         << params_.max_overlap_ratio * 100 << "%" << (contacts.wall >= 0 ? " (against a wall)" : "");
    const std::optional<std::size_t> other =
        contacts.wall >= 0 ? std::nullopt : std::optional<std::size_t>(contacts.b);
    fail(what.str(), p, step, dt, contacts.a, other, std::sqrt(speed.max_v2));
  }
}

void StabilityGuard::check_containment(const ParticleStore& p, long step, double dt) const {
  for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) {
    const Vec3& x = p.x[i];
    if (!is_finite(x)) fail("non-finite position", p, step, dt, i, std::nullopt, 0.0);
    if (walls_.cylinder) {
      const double lim = walls_.cylinder->radius + params_.escape_margin;
      if (x.x * x.x + x.y * x.y > lim * lim) fail("grain escaped through the cylinder wall", p, step, dt, i, std::nullopt, norm(p.v[i]));
    }
    if (walls_.floor && x.z < walls_.floor->z0 - params_.escape_margin)
      fail("grain escaped through the floor", p, step, dt, i, std::nullopt, norm(p.v[i]));
  }
}

}  // namespace dem
