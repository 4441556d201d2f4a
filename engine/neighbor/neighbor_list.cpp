#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>

#include "core/flat_lanes.hpp"
#include "core/lane_mask.hpp"

namespace dem {

namespace {
// The 13 neighbour-cell offsets of a half stencil: those lexicographically after (0, 0, 0) in (z, y, x).
struct Offset {
  int dx, dy, dz;
};
constexpr Offset kHalfStencil[13] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},   {-1, -1, 1},
                                     {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},   {1, 0, 1},
                                     {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};
}  // namespace

void NeighborList::build(const ParticleStore& p) {
  const double cutoff = 2.0 * p.max_radius() + skin_;
  grid_.build(p.x, cutoff);
  first_.clear();
  second_.clear();
  const auto& order = grid_.order();
  const std::size_t n_frozen = p.n_frozen;
  const std::size_t n_local = p.n_local();

  auto consider = [&](std::uint32_t a, std::uint32_t b) {
    if (a < n_frozen && b < n_frozen) return;  // frozen grains never interact with each other
    const double reach = p.radius[a] + p.radius[b] + skin_;
    if (!(norm2(p.x[a] - p.x[b]) < reach * reach)) return;
    if (a >= n_local || b >= n_local) {
      // A ghost: its owner lists the pair too. Pairs of two ghosts are the owners' alone, and the pair
      // is oriented by id, so both processes evaluate it with the same operands in the same order and
      // agree on its force and history to the bit.
      if ((a >= n_local && b >= n_local) || (is_frozen(p.family[a]) && is_frozen(p.family[b]))) return;
      first_.push_back(p.id[a] < p.id[b] ? a : b);
      second_.push_back(p.id[a] < p.id[b] ? b : a);
      return;
    }
    // Orient so that `first` is the lower index: pairs then come grouped by first grain.
    first_.push_back(std::min(a, b));
    second_.push_back(std::max(a, b));
  };

  for (int iz = 0; iz < grid_.nz(); ++iz)
    for (int iy = 0; iy < grid_.ny(); ++iy)
      for (int ix = 0; ix < grid_.nx(); ++ix) {
        const int c = grid_.index(ix, iy, iz);
        const std::uint32_t c0 = grid_.start(c), c1 = grid_.start(c + 1);
        for (std::uint32_t s = c0; s < c1; ++s)
          for (std::uint32_t u = s + 1; u < c1; ++u) consider(order[s], order[u]);
        for (const auto& o : kHalfStencil) {
          const int jx = ix + o.dx, jy = iy + o.dy, jz = iz + o.dz;
          if (jx < 0 || jy < 0 || jz < 0 || jx >= grid_.nx() || jy >= grid_.ny() || jz >= grid_.nz())
            continue;
          const int d = grid_.index(jx, jy, jz);
          const std::uint32_t d0 = grid_.start(d), d1 = grid_.start(d + 1);
          for (std::uint32_t s = c0; s < c1; ++s)
            for (std::uint32_t u = d0; u < d1; ++u) consider(order[s], order[u]);
        }
      }

  // Sort pairs by (first, second) so the force loop walks memory in grain order and the list does
  // not depend on the cell layout.
  std::vector<std::uint64_t> packed(first_.size());
  for (std::size_t k = 0; k < packed.size(); ++k) packed[k] = (std::uint64_t{first_[k]} << 32) | second_[k];
  std::sort(packed.begin(), packed.end());
  for (std::size_t k = 0; k < packed.size(); ++k) {
    first_[k] = static_cast<std::uint32_t>(packed[k] >> 32);
    second_[k] = static_cast<std::uint32_t>(packed[k] & 0xffffffffu);
  }
  if (with_history_) shear_.assign(first_.size(), Vec3{});
  x_at_build_ = p.x;
  index_first(x_at_build_.size());
  ++builds_;
}

namespace {
std::atomic<std::uint64_t> list_generations{0};
}

std::uint64_t NeighborList::Generation::next() { return ++list_generations; }

void NeighborList::index_first(std::size_t n_grains) {
  generation_.value = Generation::next();
  offsets_.assign(n_grains + 1, 0);
  for (const std::uint32_t a : first_) ++offsets_[a + 1];
  for (std::size_t i = 0; i + 1 < offsets_.size(); ++i) offsets_[i + 1] += offsets_[i];
}

void NeighborList::restore(NeighborListState s) {
  if (s.first.size() != s.second.size() || (with_history_ && s.shear.size() != s.first.size()) ||
      (!with_history_ && !s.shear.empty()))
    throw std::invalid_argument("NeighborList::restore: inconsistent state (pairs, history)");
  first_ = std::move(s.first);
  second_ = std::move(s.second);
  shear_ = std::move(s.shear);
  x_at_build_ = std::move(s.x_at_build);
  builds_ = s.builds;
  // A list without build positions is stale (a state gathered from several processes carries only the
  // pairs in contact): needs_rebuild() is true, so the next step rebuilds it, keeping its histories.
  const std::size_t n = x_at_build_.empty() ? (first_.empty() ? 0 : std::size_t{first_.back()} + 1) : x_at_build_.size();
  for (std::size_t k = 0; k < first_.size(); ++k)
    if (first_[k] >= n || (k > 0 && first_[k] < first_[k - 1]))
      throw std::invalid_argument("NeighborList::restore: pairs not sorted by a first grain of this store");
  index_first(n);
}

bool NeighborList::needs_rebuild(const ParticleStore& p) const {
  if (x_at_build_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  // Resting bottom grains never move: only the disk's and the mobile grains are checked.
  for (std::size_t i = 0; i < p.n_frozen; ++i)
    if (p.family[i] == Family::frozen_rotating && norm2(p.x[i] - x_at_build_[i]) > limit2) return true;
  // Written so that a NaN displacement asks for a rebuild too: the rebuild's containment check then
  // stops the run at this step (a NaN position touches nothing and would otherwise go unnoticed).
  // kLanes grains at a time as flat doubles (core/flat_lanes.hpp), each squared distance in norm2's
  // order, so the verdict is the one-grain form's.
  const double* __restrict x = components_of(p.x.data());
  const double* __restrict x0 = components_of(x_at_build_.data());
  const Lanes limit = broadcast(limit2);
  std::size_t i = p.n_frozen;
  for (; i + kLanes <= p.size(); i += kLanes) {
    Lanes d[3], c[3];
    for_each_part([&](auto part) __attribute__((always_inline)) {
      d[part.value] = load_lanes(x + part_at(i, part.value)) - load_lanes(x0 + part_at(i, part.value));
    });
    by_component(d, c);
    if (!all_lanes(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] <= limit)) return true;
  }
  for (; i < p.size(); ++i)
    if (!(norm2(p.x[i] - x_at_build_[i]) <= limit2)) return true;
  return false;
}

std::vector<HistoryEntry> NeighborList::harvest_history(const ParticleStore& p) const {
  std::vector<HistoryEntry> out;
  if (!with_history_) return out;
  for (std::size_t k = 0; k < first_.size(); ++k) {
    const Vec3& s = shear_[k];
    if (s.x == 0.0 && s.y == 0.0 && s.z == 0.0) continue;
    const std::uint32_t ia = p.id[first_[k]], ib = p.id[second_[k]];
    out.push_back({pair_key(ia, ib), ia < ib ? s : -s});
  }
  std::sort(out.begin(), out.end(), [](const HistoryEntry& a, const HistoryEntry& b) { return a.key < b.key; });
  return out;
}

void NeighborList::restore_history(const ParticleStore& p, const std::vector<HistoryEntry>& entries) {
  if (!with_history_ || entries.empty()) return;
  for (std::size_t k = 0; k < first_.size(); ++k) {
    const std::uint32_t ia = p.id[first_[k]], ib = p.id[second_[k]];
    const std::uint64_t key = pair_key(ia, ib);
    auto it = std::lower_bound(entries.begin(), entries.end(), key,
                               [](const HistoryEntry& e, std::uint64_t k2) { return e.key < k2; });
    if (it != entries.end() && it->key == key) shear_[k] = ia < ib ? it->shear : -it->shear;
  }
}

}  // namespace dem
