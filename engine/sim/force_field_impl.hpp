// The step's force loop for one ContactLaw composition: gravity, grain pairs from the Verlet list (in
// batches, sim/pair_kernel.hpp: double lanes, or float lanes with contact.precision = "single"), then
// each wall (in double batches, sim/wall_kernel.hpp). Everything a composition leaves out is removed at
// compile time.
#pragma once

#include <string>
#include <vector>

#include "contact/contact_law.hpp"
#include "sim/force_field.hpp"
#include "sim/force_reset.hpp"
#include "sim/pair_kernel.hpp"
#include "sim/wall_kernel.hpp"

namespace dem {

template <class Law>
class ForceFieldImpl final : public ForceField {
 public:
  // single: grain-grain contacts in SingleLanes (core/single_lanes.hpp) when no energy is tallied.
  ForceFieldImpl(Law pair_law, Law wall_law, walls::WallSet walls, Vec3 gravity, bool single = false)
      : pair_law_(pair_law), wall_law_(wall_law), walls_(walls), gravity_(gravity), single_(single) {}

  bool has_history() const override { return Law::has_history; }

  std::string describe() const override {
    std::string s;
    if (norm2(gravity_) > 0.0) s += "gravity, ";
    s += std::string(Law::normal_type::name) + " normal";
    if constexpr (Law::damping_type::active) s += ", viscous normal damping";
    if constexpr (Law::has_history) s += std::string(", tangential history (") + Law::tangential_type::name + ")";
    else if constexpr (Law::tangential_type::active) s += std::string(", tangential friction without history (") + Law::tangential_type::name + ")";
    if (single_) s += ", grain-grain contacts in single precision";
    if (walls_.cylinder) s += ", cylinder wall";
    if (walls_.floor) s += ", floor";
    return s;
  }

  void compute(ParticleStore& p, NeighborList& nl, double dt, ContactStats& stats,
               contact::ContactEnergy* energy) const override {
    const std::size_t n = p.size();
    reset_forces(p, gravity_, norm2(gravity_) > 0.0);
    if (energy) pair_forces<double>(pair_law_, p, nl, dt, stats, scratch_, energy);
    else if (single_) pair_forces<SingleLanes>(pair_law_, p, nl, dt, stats, scratch_);
    else pair_forces<Lanes>(pair_law_, p, nl, dt, stats, scratch_);
    if (!walls_.empty() && (nl.generation() != candidates_of_ || candidates_size_ != n)) find_wall_candidates(p, nl);
    if (walls_.cylinder) wall_forces(p, *walls_.cylinder, walls::WallSet::cylinder_slot, dt, stats, energy);
    if (walls_.floor) wall_forces(p, *walls_.floor, walls::WallSet::floor_slot, dt, stats, energy);
  }

 private:
  template <class Wall>
  void wall_forces(ParticleStore& p, const Wall& wall, int slot, double dt, ContactStats& stats,
                   contact::ContactEnergy* energy) const {
    const auto& candidates = wall_candidates_[static_cast<std::size_t>(slot)];
    if (energy) dem::wall_forces<double>(wall_law_, p, wall, slot, candidates, dt, stats, wall_touching_, energy);
    // scratch_.uniform is this list generation's: the pair lanes (Lanes or SingleLanes) found it just before.
    else dem::wall_forces<Lanes>(wall_law_, p, wall, slot, candidates, dt, stats, wall_touching_,
                                 static_cast<contact::NoEnergyTally*>(nullptr),
                                 scratch_.uniform ? &*scratch_.uniform : nullptr);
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
  bool single_;
};

}  // namespace dem
