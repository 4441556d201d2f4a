// The step's force loop for one ContactLaw composition: grain pairs from the Verlet list, then each
// wall, then gravity. Everything a composition leaves out is removed at compile time.
#pragma once

#include <string>

#include "contact/contact_law.hpp"
#include "sim/force_field.hpp"

namespace dem {

template <class Law>
class ForceFieldImpl final : public ForceField {
 public:
  ForceFieldImpl(Law pair_law, Law wall_law, walls::WallSet walls, Vec3 gravity)
      : pair_law_(pair_law), wall_law_(wall_law), walls_(walls), gravity_(gravity) {}

  bool has_history() const override { return Law::has_history; }

  std::string describe() const override {
    std::string s;
    if (norm2(gravity_) > 0.0) s += "gravity, ";
    s += std::string(Law::normal_type::name) + " normal";
    if constexpr (Law::damping_type::active) s += ", viscous normal damping";
    if constexpr (Law::tangential_type::active) s += std::string(", tangential history (") + Law::tangential_type::name + ")";
    if (walls_.cylinder) s += ", cylinder wall";
    if (walls_.floor) s += ", floor";
    return s;
  }

  void compute(ParticleStore& p, NeighborList& nl, double dt, ContactStats& stats) const override {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) p.f[i] = p.t[i] = Vec3{};
    pair_forces(p, nl, dt, stats);
    if (walls_.cylinder) wall_forces(p, *walls_.cylinder, walls::WallSet::cylinder_slot, dt, stats);
    if (walls_.floor) wall_forces(p, *walls_.floor, walls::WallSet::floor_slot, dt, stats);
    if (norm2(gravity_) > 0.0)
      for (std::size_t i = p.n_frozen; i < n; ++i) p.f[i] += p.mass[i] * gravity_;
  }

 private:
  void pair_forces(ParticleStore& p, NeighborList& nl, double dt, ContactStats& stats) const {
    const auto& first = nl.first();
    const auto& second = nl.second();
    Vec3 no_history{};
    ContactStats local;  // kept in registers: stats may alias nothing in the loop
    const std::size_t n_pairs = nl.size();
    for (std::size_t k = 0; k < n_pairs; ++k) {
      const std::uint32_t a = first[k], b = second[k];
      const Vec3 dx = p.x[a] - p.x[b];
      const double r2 = norm2(dx);
      const double reach = p.radius[a] + p.radius[b];
      if (r2 >= reach * reach) {
        if constexpr (Law::has_history) {  // separated: the contact is over
          Vec3& s = nl.shear()[k];
          if (s.x != 0.0 || s.y != 0.0 || s.z != 0.0) s = Vec3{};
        }
        continue;
      }
      const double r = std::sqrt(r2);
      contact::PairKinematics kin;
      kin.n = dx * (1.0 / r);
      kin.overlap = reach - r;
      kin.diameter = reach;  // mean diameter (d_i + d_j) / 2
      kin.m_eff = 1.0 / (p.inv_mass[a] + p.inv_mass[b]);  // = m_mobile against a frozen grain
      const Vec3 v_rel = p.v[a] - p.v[b];
      kin.v_n = dot(v_rel, kin.n);
      // Lever arms to the contact point, taken on the plane where the two spheres intersect:
      // a_a = (r^2 + R_a^2 - R_b^2) / 2r, a_a + a_b = r, so the pair exerts no net torque and total
      // angular momentum is conserved exactly.
      double arm_a = 0.0, arm_b = 0.0;
      if constexpr (Law::tangential_type::active) {
        const double ra = p.radius[a], rb = p.radius[b];
        arm_a = 0.5 * (r + (ra * ra - rb * rb) / r);
        arm_b = r - arm_a;
        const Vec3 spin = arm_a * p.w[a] + arm_b * p.w[b];
        kin.v_t = v_rel - kin.v_n * kin.n - cross(spin, kin.n);
      }
      Vec3& shear = [&]() -> Vec3& {
        if constexpr (Law::has_history) return nl.shear()[k];
        else return no_history;
      }();
      const contact::ContactForce cf = pair_law_.evaluate(kin, shear, dt);
      p.f[a] += cf.force;
      p.f[b] -= cf.force;
      if constexpr (Law::tangential_type::active) {
        // Torque of F_t applied at the contact point: -a_a n x F_t on a, -a_b n x F_t on b.
        const Vec3 nxf = cross(kin.n, cf.tangential);
        p.t[a] -= arm_a * nxf;
        p.t[b] -= arm_b * nxf;
      }
      local.note(kin.overlap / kin.diameter, a, b, -1);
      ++local.contacts;
    }
    stats.merge(local);
  }

  template <class Wall>
  void wall_forces(ParticleStore& p, const Wall& wall, int slot, double dt, ContactStats& stats) const {
    Vec3 no_history{};
    for (std::size_t i = p.n_frozen; i < p.size(); ++i) {
      contact::PairKinematics kin;
      if (!wall.touches(p.x[i], p.radius[i], kin.n, kin.overlap)) {
        if constexpr (Law::has_history) p.wall_shear[static_cast<std::size_t>(slot)][i] = Vec3{};
        continue;
      }
      kin.diameter = 2.0 * p.radius[i];  // wall radius -> infinity: d = d_i
      kin.m_eff = p.mass[i];             // wall mass -> infinity: m_eff = m_i
      kin.v_n = dot(p.v[i], kin.n);
      // The contact point lies on the wall surface, at R_i - delta from the centre.
      const double arm = p.radius[i] - kin.overlap;
      if constexpr (Law::tangential_type::active)
        kin.v_t = p.v[i] - kin.v_n * kin.n - arm * cross(p.w[i], kin.n);
      Vec3& shear = [&]() -> Vec3& {
        if constexpr (Law::has_history) return p.wall_shear[static_cast<std::size_t>(slot)][i];
        else return no_history;
      }();
      const contact::ContactForce cf = wall_law_.evaluate(kin, shear, dt);
      p.f[i] += cf.force;
      if constexpr (Law::tangential_type::active) p.t[i] -= arm * cross(kin.n, cf.tangential);
      (void)arm;
      stats.note(kin.overlap / kin.diameter, static_cast<std::uint32_t>(i), 0, slot);
    }
  }

  Law pair_law_, wall_law_;
  walls::WallSet walls_;
  Vec3 gravity_;
};

}  // namespace dem
