// The step's force loop for one ContactLaw composition: gravity, grain pairs from the Verlet list (in
// batches, sim/pair_kernel.hpp), then each wall. Everything a composition leaves out is removed at compile time.
#pragma once

#include <string>
#include <vector>

#include "contact/contact_law.hpp"
#include "sim/force_field.hpp"
#include "sim/pair_kernel.hpp"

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
    if constexpr (Law::has_history) s += std::string(", tangential history (") + Law::tangential_type::name + ")";
    else if constexpr (Law::tangential_type::active) s += std::string(", tangential friction without history (") + Law::tangential_type::name + ")";
    if (walls_.cylinder) s += ", cylinder wall";
    if (walls_.floor) s += ", floor";
    return s;
  }

  void compute(ParticleStore& p, NeighborList& nl, double dt, ContactStats& stats,
               contact::ContactEnergy* energy) const override {
    const std::size_t n = p.size();
    // Forces start from gravity on the mobile grains (the same pass that clears them), from zero elsewhere.
    const bool weighed = norm2(gravity_) > 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      p.f[i] = weighed && i >= p.n_frozen ? p.mass[i] * gravity_ : Vec3{};
      p.t[i] = Vec3{};
    }
    if (energy) pair_forces<double>(pair_law_, p, nl, dt, stats, scratch_, energy);
    else pair_forces<Lanes>(pair_law_, p, nl, dt, stats, scratch_);
    if (!walls_.empty() && (nl.generation() != candidates_of_ || candidates_size_ != n)) find_wall_candidates(p, nl);
    if (walls_.cylinder) wall_forces(p, *walls_.cylinder, walls::WallSet::cylinder_slot, dt, stats, energy);
    if (walls_.floor) wall_forces(p, *walls_.floor, walls::WallSet::floor_slot, dt, stats, energy);
  }

 private:
  template <class Wall>
  void wall_forces(ParticleStore& p, const Wall& wall, int slot, double dt, ContactStats& stats,
                   contact::ContactEnergy* energy) const {
    if (energy) wall_forces_one_by_one(p, wall, slot, dt, stats, energy);
    else wall_forces_in_lanes(p, wall, slot, dt, stats);
  }

  // The mobile grains that may touch each wall before the list is next rebuilt. Until then no grain
  // moves more than skin/2 from where it was at the build, and the current positions are within skin/2
  // of those, so a margin of one skin is safe. Others cannot touch: their wall history is zero (as
  // evaluating them would make it).
  void find_wall_candidates(ParticleStore& p, const NeighborList& nl) const {
    auto collect = [&](const auto& wall, int slot) {
      auto& list = wall_candidates_[static_cast<std::size_t>(slot)];
      list.clear();
      for (std::size_t i = p.n_frozen; i < p.n_local(); ++i) {
        if (wall.may_touch(p.x[i], p.radius[i], nl.skin())) list.push_back(static_cast<std::uint32_t>(i));
        else if constexpr (Law::has_history) p.wall_shear[static_cast<std::size_t>(slot)][i] = Vec3{};
      }
    };
    if (walls_.cylinder) collect(*walls_.cylinder, walls::WallSet::cylinder_slot);
    if (walls_.floor) collect(*walls_.floor, walls::WallSet::floor_slot);
    candidates_of_ = nl.generation();
    candidates_size_ = p.size();
  }

  // Grain-wall contacts one at a time (the reference, and with an energy tally).
  template <class Wall>
  void wall_forces_one_by_one(ParticleStore& p, const Wall& wall, int slot, double dt, ContactStats& stats,
                              contact::ContactEnergy* energy) const {
    Vec3 no_history{};
    for (const std::uint32_t i : wall_candidates_[static_cast<std::size_t>(slot)]) {
      contact::PairKinematics<double> kin;
      if (!wall.touches(p.x[i], p.radius[i], kin.n, kin.overlap)) {
        if constexpr (Law::has_history) p.wall_shear[static_cast<std::size_t>(slot)][i] = Vec3{};
        continue;
      }
      kin.overlap_ratio = kin.overlap / (2.0 * p.radius[i]);  // wall radius -> infinity: d = d_i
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
      const contact::ContactForce<double> cf =
          energy ? wall_law_.evaluate(kin, shear, dt, energy) : wall_law_.evaluate(kin, shear, dt);
      p.f[i] += cf.force;
      if constexpr (Law::tangential_type::active) p.t[i] -= arm * cross(kin.n, cf.tangential);
      (void)arm;
      stats.note(kin.overlap_ratio, i, 0, slot);
    }
  }

  // The same in lanes, with the same IEEE operations per contact as wall_forces_one_by_one: which
  // candidates touch (and their normals and overlaps) one by one, then the touching ones' law kLanes at
  // a time. Each grain meets a wall once, so the order of the scatters changes no sum.
  template <class Wall>
  void wall_forces_in_lanes(ParticleStore& p, const Wall& wall, int slot, double dt, ContactStats& stats) const {
    constexpr int W = kLanes;
    constexpr bool kTangential = Law::tangential_type::active;
    auto& touching = wall_touching_;
    touching.clear();
    for (const std::uint32_t i : wall_candidates_[static_cast<std::size_t>(slot)]) {
      WallTouch c{i, {}, 0.0};
      if (wall.touches(p.x[i], p.radius[i], c.n, c.overlap)) touching.push_back(c);
      else if constexpr (Law::has_history) p.wall_shear[static_cast<std::size_t>(slot)][i] = Vec3{};
    }
    Vec3* history = Law::has_history ? p.wall_shear[static_cast<std::size_t>(slot)].data() : nullptr;
    for (std::size_t c0 = 0; c0 < touching.size(); c0 += W) {
      const int live = static_cast<int>(std::min<std::size_t>(W, touching.size() - c0));
      std::uint32_t ia[W];
      contact::PairKinematics<Lanes> kin;
      Vec3T<Lanes> v, w, shear;
      Lanes radius, mass;
      for (int j = 0; j < W; ++j) {  // spare lanes repeat the last contact
        const WallTouch& c = touching[c0 + static_cast<std::size_t>(std::min(j, live - 1))];
        ia[j] = c.i;
        lanes::set(kin.n, j, c.n);
        kin.overlap[j] = c.overlap;
        radius[j] = p.radius[c.i];
        mass[j] = p.mass[c.i];
        lanes::set(v, j, p.v[c.i]);
        if constexpr (kTangential) lanes::set(w, j, p.w[c.i]);
        if constexpr (Law::has_history) lanes::set(shear, j, history[c.i]);
      }
      kin.overlap_ratio = kin.overlap / (2.0 * radius);  // wall radius -> infinity: d = d_i
      kin.m_eff = mass;                                 // wall mass -> infinity: m_eff = m_i
      kin.v_n = dot(v, kin.n);
      const Lanes arm = radius - kin.overlap;  // the contact point lies on the wall surface
      if constexpr (kTangential) kin.v_t = v - kin.v_n * kin.n - arm * cross(w, kin.n);
      const contact::ContactForce<Lanes> cf = wall_law_.evaluate(kin, shear, dt);
      Vec3T<Lanes> torque;
      if constexpr (kTangential) torque = arm * cross(kin.n, cf.tangential);
      for (int j = 0; j < live; ++j) {
        const std::uint32_t i = ia[j];
        p.f[i] += lanes::get(cf.force, j);
        if constexpr (kTangential) p.t[i] -= lanes::get(torque, j);
        if constexpr (Law::has_history) history[i] = lanes::get(shear, j);
        stats.note(kin.overlap_ratio[j], i, 0, slot);
      }
    }
  }

  struct WallTouch {
    std::uint32_t i;
    Vec3 n;
    double overlap;
  };

  Law pair_law_, wall_law_;
  // Scratch and caches of the step loop (one simulation per force field): the step's contacts, and the
  // wall candidates of the list generation candidates_of_.
  mutable ContactScratch scratch_;
  mutable std::vector<std::uint32_t> wall_candidates_[walls::WallSet::slots];
  mutable std::vector<WallTouch> wall_touching_;  // the step's grains touching the wall at hand
  mutable std::uint64_t candidates_of_ = 0;
  mutable std::size_t candidates_size_ = 0;
  walls::WallSet walls_;
  Vec3 gravity_;
};

}  // namespace dem
