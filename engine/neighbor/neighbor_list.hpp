// Half Verlet list of candidate contacts, built from linked cells, with each pair's tangential history
// stored beside it (no look-up in the force loop).
//
// A pair (i, j) is listed if |x_i - x_j| < R_i + R_j + skin and not both grains are frozen. The list
// stays valid until some grain has moved more than skin/2 since the build. Across a rebuild the history
// of pairs in contact is carried over by matching grain ids (never indices, which a spatial sort
// changes): harvest_history() before reordering the grains, build(), then restore_history().
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "neighbor/cell_grid.hpp"
#include "particles/particle_store.hpp"

namespace dem {

// Everything a list holds between builds: enough to continue a run bit for bit after a restart.
struct NeighborListState {
  std::vector<std::uint32_t> first, second;
  std::vector<Vec3> shear;       // empty without friction
  std::vector<Vec3> x_at_build;  // positions at the last build (the rebuild criterion)
  long builds = 0;
};

struct HistoryEntry {
  std::uint64_t key;  // (lower id << 32) | higher id
  Vec3 shear;         // Delta s_t oriented as for (lower id, higher id)
};

class NeighborList {
 public:
  NeighborList(double skin, bool with_history) : skin_(skin), with_history_(with_history) {}

  void build(const ParticleStore& p);
  bool needs_rebuild(const ParticleStore& p) const;

  // Pairs currently in contact (non-zero history), keyed by ids and sorted by key.
  std::vector<HistoryEntry> harvest_history(const ParticleStore& p) const;
  void restore_history(const ParticleStore& p, const std::vector<HistoryEntry>& entries);

  std::size_t size() const { return first_.size(); }
  const std::vector<std::uint32_t>& first() const { return first_; }
  const std::vector<std::uint32_t>& second() const { return second_; }
  // The pairs whose first grain is i are [offsets()[i], offsets()[i + 1]) (pairs are sorted by first):
  // the force loop visits one grain's pairs together and keeps its force in registers.
  const std::vector<std::uint32_t>& offsets() const { return offsets_; }
  std::vector<Vec3>& shear() { return shear_; }
  const std::vector<Vec3>& shear() const { return shear_; }
  bool with_history() const { return with_history_; }
  double skin() const { return skin_; }
  const CellGrid& grid() const { return grid_; }
  long builds() const { return builds_; }
  void set_builds(long n) { builds_ = n; }  // a restored run's count (Simulation::distribute)
  // Unique in the process for each build or restore of any list: caches of what depends on the list
  // (the force field's wall candidates) compare it to know they are stale.
  std::uint64_t generation() const { return generation_.value; }

  NeighborListState state() const { return {first_, second_, shear_, x_at_build_, builds_}; }
  // Takes a state captured from a list with the same skin and history setting.
  void restore(NeighborListState s);

 private:
  double skin_;
  bool with_history_;
  void index_first(std::size_t n_grains);  // offsets_ from first_, and a new generation

  std::vector<std::uint32_t> first_, second_, offsets_;
  std::vector<Vec3> shear_;
  std::vector<Vec3> x_at_build_;
  CellGrid grid_;
  long builds_ = 0;
  // A copy is another list (its histories will diverge from the original's), so it draws a new number.
  struct Generation {
    std::uint64_t value = 0;
    Generation() = default;
    Generation(const Generation&) : value(next()) {}
    Generation& operator=(const Generation&) { value = next(); return *this; }
    Generation(Generation&&) = default;
    Generation& operator=(Generation&&) = default;
    static std::uint64_t next();
  } generation_;
};

inline std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32) | b : (std::uint64_t{b} << 32) | a;
}

}  // namespace dem
