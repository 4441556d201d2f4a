// Grain-grain contact forces of one ContactLaw composition, in two passes over the Verlet list:
//   1. find the pairs in contact, and end the tangential history of pairs that separated (in the step
//      loop kLanes listed pairs at a time: find_contacts_in_lanes);
//   2. evaluate the contacts in batches (T = Lanes: kLanes contacts per batch, core/lanes.hpp): gather
//      both grains' state into lanes (each Vec3 with one vector load, transposed in registers:
//      quad_at, core/lane_transpose.hpp), run the law once for the batch, then scatter forces, torques
//      and histories lane by lane in list order.
// Forces are summed in list order and every lane computes with the same IEEE operations as a single
// contact, so T = double (one contact at a time) gives the same bits; tests check it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <type_traits>
#include <vector>

#include "contact/contact_law.hpp"
#include "core/lane_mask.hpp"
#include "core/lane_transpose.hpp"
#include "core/lanes.hpp"
#include "core/single_lanes.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_store.hpp"
#include "sim/contact_stats.hpp"

namespace dem {

// Grains of one radius whose mobile ones all have one mass (frozen ones: inverse mass 0), as in every
// monodisperse scene. The lanes then need not gather radii, and the values the law would compute from
// them per contact are these, computed once with the same IEEE operations (so the same bits):
//   reach = R + R, overlap / reach = overlap when reach = 1 (division by one is exact),
//   lever arms a_a = a_b = r / 2 ((R^2 - R^2) / r = +0 exactly, and r - r/2 = r/2 exactly),
//   m_eff = 1 / (1/m + 1/m) between mobile grains, 1 / (1/m + 0) against a frozen one.
struct UniformGrains {
  double radius, inv_mass, mass;
  double diameter;      // radius + radius (= 2 radius exactly)
  bool unit_diameter;   // diameter == 1
  double m_eff_mobile;  // 1 / (inv_mass + inv_mass)
  double m_eff_frozen;  // 1 / (inv_mass + 0)
  // Whether the frozen grains are exactly those below index n_frozen (a store without ghosts, as in a
  // serial run): the lanes then take a grain's inverse mass (inv_mass or 0) from its index instead of
  // loading it.
  bool frozen_by_index;
  std::uint32_t n_frozen;
};

// The grains' UniformGrains (ghosts included), or none if their radii or mobile masses differ.
inline std::optional<UniformGrains> uniform_grains(const ParticleStore& p) {
  if (p.size() == 0) return std::nullopt;
  UniformGrains u{};
  u.radius = p.radius[0];
  bool any_mobile = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.radius[i] != u.radius) return std::nullopt;
    if (p.inv_mass[i] == 0.0) continue;  // frozen
    if (!any_mobile) u.inv_mass = p.inv_mass[i], u.mass = p.mass[i], any_mobile = true;
    else if (p.inv_mass[i] != u.inv_mass || p.mass[i] != u.mass) return std::nullopt;
  }
  if (!any_mobile) return std::nullopt;
  u.frozen_by_index = p.n_ghost == 0;
  for (std::size_t i = 0; i < p.size() && u.frozen_by_index; ++i) u.frozen_by_index = (p.inv_mass[i] == 0.0) == (i < p.n_frozen);
  u.n_frozen = static_cast<std::uint32_t>(p.n_frozen);
  u.diameter = u.radius + u.radius;
  u.unit_diameter = u.diameter == 1.0;
  u.m_eff_mobile = 1.0 / (u.inv_mass + u.inv_mass);
  u.m_eff_frozen = 1.0 / (u.inv_mass + 0.0);
  return u;
}

// Element i of a Vec3 array as a Quad for transpose_records (core/lane_transpose.hpp): its three
// components in one vector load, whose fourth lane holds element i + 1's first component and is not
// used, so element i + 1 must exist (callers take batches holding the last element apart). A batch
// loads a grain's position, velocity or spin with one load each and a transpose, where gathering the
// doubles one by one took most of the passes' time, and the arrays stay as dense as they are:
// neighbours' state shares cache lines, which a padded copy would spread (and copying it each step
// costs its own traffic: measured, bench/README.md).
[[gnu::always_inline]] inline Quad quad_at(const Vec3* a, std::uint32_t i) { return load_quad(&a[i]); }

// The largest of n indices.
[[gnu::always_inline]] inline std::uint32_t largest(const std::uint32_t* index, int n) {
  std::uint32_t top = 0;
  for (int j = 0; j < n; ++j) top = std::max(top, index[j]);
  return top;
}

// Scratch of a step, reused: the list index of each contact (its grains are nl.first()[k] and
// nl.second()[k]), which listed pairs touched at the last evaluation (for the list generation
// `touched_of`), and whether the grains are uniform (found at each list generation: radii and masses
// change only where the list is rebuilt).
struct ContactScratch {
  // Room after the contacts for a batch's spare lanes: the widest batch of any instruction set (16
  // SingleLanes with AVX-512), so that the struct is one definition at every width.
  static constexpr std::size_t kPad = 16;
  std::vector<std::uint32_t> pair;
  // In the lanes (find_contacts_in_lanes writes them): the contacts' grains in the order of `pair`
  // (first_of[c] = nl.first()[pair[c]]), and in all three kPad copies of the last contact after the
  // `listed_contacts` contacts, so that pass 2 takes a batch's indices with vector copies, its spare
  // lanes repeating the last contact.
  std::vector<std::uint32_t> first_of, second_of;
  std::size_t listed_contacts = SIZE_MAX;  // SIZE_MAX: not written for this step's contacts
  std::vector<std::uint8_t> touched;
  std::uint64_t touched_of = 0;
  std::optional<UniformGrains> uniform;
  std::uint64_t uniform_of = 0;
  std::size_t uniform_size = 0;
};

static_assert(ContactScratch::kPad >= static_cast<std::size_t>(kSingleLanes), "a batch's spare lanes fit the padding");

// scratch.uniform for this list generation.
inline const std::optional<UniformGrains>& find_uniform(const ParticleStore& p, const NeighborList& nl, ContactScratch& scratch) {
  if (scratch.uniform_of != nl.generation() || scratch.uniform_size != p.size()) {
    scratch.uniform = uniform_grains(p);
    scratch.uniform_of = nl.generation();
    scratch.uniform_size = p.size();
  }
  return scratch.uniform;
}

namespace lanes {
template <class T>
inline constexpr int count = std::is_same_v<T, double> ? 1 : std::is_same_v<T, SingleLanes> ? kSingleLanes : kLanes;
template <class T>
[[gnu::always_inline]] inline void set(T& v, int j, double value) {
  if constexpr (std::is_same_v<T, double>) v = value, (void)j;
  else if constexpr (std::is_same_v<T, SingleLanes>) v.v[j] = static_cast<float>(value);
  else v[j] = value;
}
template <class T>
[[gnu::always_inline]] inline double get(const T& v, int j) {
  if constexpr (std::is_same_v<T, double>) return (void)j, v;
  else return v[j];
}
template <class T>
[[gnu::always_inline]] inline void set(Vec3T<T>& v, int j, const Vec3& value) {
  set(v.x, j, value.x);
  set(v.y, j, value.y);
  set(v.z, j, value.z);
}
template <class T>
[[gnu::always_inline]] inline Vec3 get(const Vec3T<T>& v, int j) {
  return {get(v.x, j), get(v.y, j), get(v.z, j)};
}
}  // namespace lanes

// Whether some lane's ratio is not within `largest` (as ContactStats::note asks: NaN is not within, and
// nothing is within a NaN).
template <class T>
[[gnu::always_inline]] inline bool any_exceeds(const T& ratio, double largest) {
  if constexpr (std::is_same_v<T, double>) {
    return !(ratio <= largest);
  } else if constexpr (std::is_same_v<T, Lanes>) {
    return mask_bits(~(ratio <= broadcast(largest))) != 0;
  } else {
    for (int j = 0; j < lanes::count<T>; ++j)
      if (!(static_cast<double>(ratio[j]) <= largest)) return true;
    return false;
  }
}

// Pass 1: the pairs of `nl` in contact, in list order.
template <bool WithHistory>
std::size_t find_contacts(const ParticleStore& p, NeighborList& nl, ContactScratch& out) {
  const std::uint32_t* __restrict offsets = nl.offsets().data();
  const std::uint32_t* __restrict second = nl.second().data();
  const Vec3* __restrict x = p.x.data();
  const double* __restrict radius = p.radius.data();
  Vec3* __restrict history = WithHistory ? nl.shear().data() : nullptr;
  out.pair.resize(nl.size());
  if (WithHistory && (out.touched_of != nl.generation() || out.touched.size() != nl.size())) {
    out.touched.assign(nl.size(), 1);  // a new list: any pair may hold a history
    out.touched_of = nl.generation();
  }
  std::uint8_t* __restrict touched_before = out.touched.data();
  std::uint32_t* __restrict pair = out.pair.data();
  out.listed_contacts = SIZE_MAX;
  std::size_t n = 0;
  const std::size_t n_first = nl.offsets().empty() ? 0 : nl.offsets().size() - 1;
  for (std::size_t a = 0; a < n_first; ++a) {
    const Vec3 xa = x[a];
    const double ra = radius[a];
    for (std::uint32_t k = offsets[a]; k < offsets[a + 1]; ++k) {
      const double reach = ra + radius[second[k]];
      const bool touching = norm2(xa - x[second[k]]) < reach * reach;
      // Half the listed pairs touch, at random: no branch on it to mispredict. The entry is written
      // always and kept only if touching. A history is zeroed when its pair separates (rare, so that
      // branch is predictable), and only then is the history touched in memory.
      pair[n] = k;
      n += touching ? 1 : 0;
      if constexpr (WithHistory) {
        if (touched_before[k] > static_cast<std::uint8_t>(touching)) history[k] = Vec3{};  // one branch, not two
        touched_before[k] = touching;
      }
    }
  }
  return n;
}

// Pass 1 in Lanes: the pairs find_contacts finds, in list order, with the same IEEE operations per
// pair, kLanes listed pairs at a time (positions loaded with quad_at). The touching ones' indices are
// packed (core/lane_mask.hpp), and their touched bytes written at once; the histories of pairs that
// separated (rare) are zeroed one by one. With `uniform` the reach is its diameter.
inline namespace SHEAR3D_LANES_NAMESPACE {  // its body depends on kLanes, its name does not (core/lanes.hpp)
template <bool WithHistory>
std::size_t find_contacts_in_lanes(const ParticleStore& p, NeighborList& nl, ContactScratch& out,
                                   const UniformGrains* uniform) {
  const std::uint32_t* __restrict first = nl.first().data();
  const std::uint32_t* __restrict second = nl.second().data();
  const Vec3* __restrict x = p.x.data();
  const double* __restrict radius = p.radius.data();
  const std::size_t n_grains = p.size();
  Vec3* __restrict history = WithHistory ? nl.shear().data() : nullptr;
  const std::size_t listed = nl.size();
  // pack_set_lanes and pack_set_values write kLanes values from pair + n (first_of + n, second_of + n),
  // and n <= k0: they end within the list's size. The kPad after it take the last contact's copies.
  out.pair.resize(listed + ContactScratch::kPad);
  out.first_of.resize(listed + ContactScratch::kPad);
  out.second_of.resize(listed + ContactScratch::kPad);
  if (WithHistory && (out.touched_of != nl.generation() || out.touched.size() != listed)) {
    out.touched.assign(listed, 1);  // a new list: any pair may hold a history
    out.touched_of = nl.generation();
  }
  std::uint8_t* __restrict touched_before = out.touched.data();
  std::uint32_t* __restrict pair = out.pair.data();
  std::uint32_t* __restrict first_of = out.first_of.data();
  std::uint32_t* __restrict second_of = out.second_of.data();
  std::size_t n = 0;
  // One listed pair as find_contacts takes it: the last ones (fewer than kLanes), and batches that
  // hold the store's last grain.
  auto one_pair = [&](std::size_t k) {
    const double reach = radius[first[k]] + radius[second[k]];
    const bool touching = norm2(x[first[k]] - x[second[k]]) < reach * reach;
    pair[n] = static_cast<std::uint32_t>(k);
    first_of[n] = first[k];
    second_of[n] = second[k];
    n += touching ? 1 : 0;
    if constexpr (WithHistory) {
      if (touched_before[k] > static_cast<std::uint8_t>(touching)) history[k] = Vec3{};
      touched_before[k] = touching;
    }
  };
  std::size_t k0 = 0;
  for (; k0 + kLanes <= listed; k0 += kLanes) {
    // Pairs are sorted by their first grain: the batch's last first grain is its largest.
    if (std::max(first[k0 + kLanes - 1], largest(second + k0, kLanes)) + 1 >= n_grains) {
      for (std::size_t k = k0; k < k0 + kLanes; ++k) one_pair(k);
      continue;
    }
    Lanes q[4];
    transpose_records([&](int j) { return quad_at(x, first[k0 + j]); }, q);
    const Vec3T<Lanes> xa{q[0], q[1], q[2]};
    transpose_records([&](int j) { return quad_at(x, second[k0 + j]); }, q);
    const Vec3T<Lanes> xb{q[0], q[1], q[2]};
    Lanes reach;
    if (uniform) {
      reach = broadcast(uniform->diameter);
    } else {
      Lanes ra{}, rb{};
      for (int j = 0; j < kLanes; ++j) ra[j] = radius[first[k0 + j]], rb[j] = radius[second[k0 + j]];
      reach = ra + rb;
    }
    const unsigned touching = mask_bits(norm2(xa - xb) < reach * reach);
    pack_set_values(touching, first + k0, first_of + n);
    pack_set_values(touching, second + k0, second_of + n);
    n += pack_set_lanes(touching, static_cast<std::uint32_t>(k0), pair + n);
    if constexpr (WithHistory) {
      std::uint64_t before = 0;
      std::memcpy(&before, touched_before + k0, kLanes);
      const std::uint64_t now = spread_to_bytes(touching);
      std::memcpy(touched_before + k0, &now, kLanes);
      if (const std::uint64_t separated = before & ~now)
        for (int j = 0; j < kLanes; ++j)
          if ((separated >> (8 * j)) & 1u) history[k0 + j] = Vec3{};
    }
  }
  for (std::size_t k = k0; k < listed; ++k) one_pair(k);
  if (n > 0) {
    for (std::size_t j = 0; j < ContactScratch::kPad; ++j)
      pair[n + j] = pair[n - 1], first_of[n + j] = first_of[n - 1], second_of[n + j] = second_of[n - 1];
    out.listed_contacts = n;
  } else {
    out.listed_contacts = SIZE_MAX;
  }
  return n;
}
}  // namespace SHEAR3D_LANES_NAMESPACE

// The inverse masses of kLanes grains from their indices, with u.frozen_by_index: u.inv_mass, or 0
// below u.n_frozen (the values the store holds, without loading them).
inline namespace SHEAR3D_LANES_NAMESPACE {  // its body and return type depend on kLanes (core/lanes.hpp)
[[gnu::always_inline]] inline Lanes inverse_masses_by_index(const std::uint32_t* index, const UniformGrains& u) {
  using LaneIndex = std::uint32_t __attribute__((vector_size(4 * kLanes)));
  LaneIndex i;
  std::memcpy(&i, index, sizeof i);
  const LaneMask mobile = __builtin_convertvector(i >= u.n_frozen, LaneMask);  // -1 widens to -1
  return select(mobile, broadcast(u.inv_mass), Lanes{});
}
}  // namespace SHEAR3D_LANES_NAMESPACE

// Both grains' state of a contact (of W contacts in lanes), as pass 2 gathers it: the differences the
// law reads, dx = x_a - x_b and v_rel = v_a - v_b, taken as the state is gathered (one value instead of
// two kept for the law).
template <class T>
struct PairState {
  Vec3T<T> dx, v_rel, wa, wb, shear;
  T ra, rb, inv_ma, inv_mb;
};

// What pass 2 scatters besides the new history (left in PairState::shear): the force on a, both
// torques, and the overlap for the stats.
template <class T>
struct PairResult {
  Vec3T<T> force, torque_a, torque_b;
  T overlap_ratio;
};

// A contact's evaluation in five steps, each the same IEEE operations for T = double and in every lane
// of T = Lanes: pair_distance, pair_geometry, the law's prepare and trial (contact/contact_law.hpp),
// and pair_result (the law's finish and the torques). evaluate_pair runs them in order for one batch;
// the double-lanes kernel runs each step over a chunk's batches before the next (see below).

// 1. The distance of the centres and its inverse.
template <class T>
struct PairDistance {
  T r, inv_r;
};
template <class T>
[[gnu::always_inline]] inline PairDistance<T> pair_distance(const PairState<T>& s) {
  const T r = sqrt_of(norm2(s.dx));
  return {r, 1.0 / r};
}

// 2. The geometry and relative motion the law reads, and the lever arms. With `uniform` (lanes only),
// s.ra and s.rb are not read, and what they give is taken from it.
template <class T>
struct PairGeometry {
  contact::PairKinematics<T> kin;
  T arm_a{}, arm_b{};
};
template <class T, bool Tangential>
[[gnu::always_inline]] inline PairGeometry<T> pair_geometry(const PairState<T>& s, const PairDistance<T>& d,
                                                            const UniformGrains* uniform) {
  const T& r = d.r;
  const T reach = uniform ? constant<T>(uniform->diameter) : s.ra + s.rb;  // the mean diameter (d_a + d_b) / 2
  PairGeometry<T> g;
  contact::PairKinematics<T>& kin = g.kin;
  kin.n = s.dx * d.inv_r;
  kin.overlap = reach - r;
  // Pass 1 found the pair touching in double, where r < reach then holds here too. In floats a grazing
  // pair's r may round past the reach: it touches by less than floats resolve, so its overlap is zero,
  // not negative (the Hertz law's square root would make it NaN). A NaN overlap stays NaN.
  if constexpr (std::is_same_v<T, SingleLanes>) kin.overlap = select(kin.overlap < 0.0, constant<T>(0.0), kin.overlap);
  kin.overlap_ratio = uniform && uniform->unit_diameter ? kin.overlap : kin.overlap / reach;
  const T inv_sum = s.inv_ma + s.inv_mb;
  if (uniform) {  // no pair of two frozen grains is listed
    if constexpr (std::is_same_v<T, SingleLanes>) {  // the general path's float operations on the one mass
      const T inv = constant<T>(uniform->inv_mass);
      kin.m_eff = select(inv_sum > inv, 1.0 / (inv + inv), 1.0 / (inv + 0.0));
    } else {
      kin.m_eff = select(inv_sum > uniform->inv_mass, constant<T>(uniform->m_eff_mobile), constant<T>(uniform->m_eff_frozen));
    }
  } else {
    kin.m_eff = 1.0 / inv_sum;  // = m_mobile against a frozen grain
  }
  const Vec3T<T>& v_rel = s.v_rel;
  kin.v_n = dot(v_rel, kin.n);
  // Lever arms to the contact point, taken on the plane where the two spheres intersect:
  // a_a = (r^2 + R_a^2 - R_b^2) / 2r, a_a + a_b = r, so the pair exerts no net torque and total
  // angular momentum is conserved exactly.
  if constexpr (Tangential) {
    if (uniform) {
      g.arm_a = 0.5 * r;
      g.arm_b = g.arm_a;
    } else {
      g.arm_a = 0.5 * (r + (s.ra * s.ra - s.rb * s.rb) * d.inv_r);
      g.arm_b = r - g.arm_a;
    }
    const Vec3T<T> spin = g.arm_a * s.wa + g.arm_b * s.wb;
    kin.v_t = v_rel - kin.v_n * kin.n - cross(spin, kin.n);
  }
  return g;
}

// 5. The law's finish (s.shear is updated in place) and the torques. (3 and 4 are the law's prepare and
// trial.)
template <class T, class Law, class Tally>
[[gnu::always_inline]] inline PairResult<T> pair_result(const Law& law, const PairGeometry<T>& g, PairState<T>& s, const T& before,
                                                        const typename Law::template TrialOf<T>& trial, double dt, Tally* tally,
                                                        bool uniform) {
  constexpr bool kTangential = Law::tangential_type::active;
  const contact::ContactForce<T> cf = law.finish(g.kin, s.shear, before, trial, dt, tally);
  PairResult<T> out;
  out.force = cf.force;
  out.overlap_ratio = g.kin.overlap_ratio;
  // Torque of F_t applied at the contact point: -a_a n x F_t on a, -a_b n x F_t on b.
  if constexpr (kTangential) {
    const Vec3T<T> nxf = cross(g.kin.n, cf.tangential);
    out.torque_a = g.arm_a * nxf;
    out.torque_b = uniform ? out.torque_a : g.arm_b * nxf;
  }
  return out;
}

// All steps for one batch (s.shear is updated in place).
template <class T, class Law, class Tally>
[[gnu::always_inline]] inline PairResult<T> evaluate_pair(const Law& law, PairState<T>& s, double dt, Tally* tally,
                                                          const UniformGrains* uniform = nullptr) {
  const PairGeometry<T> g = pair_geometry<T, Law::tangential_type::active>(s, pair_distance(s), uniform);
  const T before = law.prepare(g.kin, s.shear);
  const auto trial = law.trial(g.kin, s.shear, before, dt, tally);
  return pair_result<T>(law, g, s, before, trial, dt, tally, uniform != nullptr);
}

// Pass 2 for the contacts pass 1 found. Torques only with a tangential law, histories only with one.
// With a ContactEnergy tally (T = double only) the contacts' energy flows are added to it.
//
// In lanes, contacts go in chunks of kChunk batches, each chunk in three parts: gather every batch's
// state, evaluate every batch, scatter every batch. The evaluations of a chunk depend on nothing but
// their own gathered state. In double lanes they go one step at a time (the steps above): each step
// over every batch of the chunk before the next step. A batch's evaluation is one long chain of square
// roots and divisions (some 150 cycles), longer than what the processor can look ahead over; a step's
// chain is a fifth of it, so the processor overlaps the step's batches. (Measured against batch by
// batch: avx2 11-12% faster, avx512 0-1%. Float lanes are faster batch by batch, by 12% with avx2 and
// 5% with avx512, and stay so. bench/README.md.) A chunk's state (kChunk W contacts) stays in L1.
// Forces are still summed contact by contact in list order.

template <class T, bool Uniform, class Law, class Tally>
void contact_forces_of(const Law& law, ParticleStore& p, NeighborList& nl, const ContactScratch& contacts,
                       std::size_t n_contacts, double dt, ContactStats& stats, Tally* tally, const UniformGrains* uniform) {
  static_assert(!Tally::active || std::is_same_v<T, double>, "energy tallies are one contact at a time");
  constexpr int W = lanes::count<T>;
  constexpr int kChunk = std::is_same_v<T, double> ? 1 : 8;
  constexpr bool kTangential = Law::tangential_type::active;
  const std::uint32_t* __restrict first = nl.first().data();
  const std::uint32_t* __restrict second = nl.second().data();
  Vec3* __restrict history = Law::has_history ? nl.shear().data() : nullptr;
  const Vec3* __restrict x = p.x.data();
  const Vec3* __restrict v = p.v.data();
  const Vec3* __restrict w = p.w.data();
  const double* __restrict radius = p.radius.data();
  const double* __restrict inv_mass = p.inv_mass.data();
  Vec3* __restrict f = p.f.data();
  Vec3* __restrict t = p.t.data();
  const std::size_t n_grains = p.size();
  const std::size_t listed = nl.size();
  ContactStats local;  // kept in registers: stats may alias nothing in the loop
  std::uint32_t ka[kChunk][W], ia[kChunk][W], ib[kChunk][W];
  PairState<T> state[kChunk];
  PairResult<T> result[kChunk];
  PairDistance<T> distance[kChunk];
  PairGeometry<T> geometry[kChunk];
  T before[kChunk];
  typename Law::template TrialOf<T> trial[kChunk];
  constexpr std::size_t kPerChunk = static_cast<std::size_t>(W) * kChunk;
  for (std::size_t chunk0 = 0; chunk0 < n_contacts; chunk0 += kPerChunk) {
    const std::size_t in_chunk = std::min(kPerChunk, n_contacts - chunk0);
    const int batches = static_cast<int>((in_chunk + W - 1) / W);
    for (int b = 0; b < batches; ++b) {
      const std::size_t c0 = chunk0 + static_cast<std::size_t>(b) * W;
      const int live = static_cast<int>(std::min<std::size_t>(W, n_contacts - c0));
      PairState<T>& s = state[b];
      if constexpr (!std::is_same_v<T, double>) {  // the batch's list indices and grains
        if (contacts.listed_contacts == n_contacts) {  // as pass 1 in lanes wrote them, padded
          std::memcpy(ka[b], &contacts.pair[c0], sizeof ka[b]);
          std::memcpy(ia[b], &contacts.first_of[c0], sizeof ia[b]);
          std::memcpy(ib[b], &contacts.second_of[c0], sizeof ib[b]);
        } else {
          for (int j = 0; j < W; ++j) {  // spare lanes of the last batch repeat its last contact
            const std::size_t c = c0 + static_cast<std::size_t>(std::min(j, live - 1));
            const std::uint32_t k = contacts.pair[c];
            ka[b][j] = k;
            ia[b][j] = first[k];
            ib[b][j] = second[k];
          }
        }
      }
      if constexpr (std::is_same_v<T, Lanes>) {
        // A batch with the store's last grain takes the lane-by-lane path below (quad_at).
        // (Contacts are in list order, sorted by their first grain: the last lane's is the largest.)
        if (std::max(ia[b][W - 1], largest(ib[b], W)) + 1 < n_grains) {
        Lanes q[4];
        if constexpr (Law::has_history) {
          // A history and the next one's first component in one load, when there is a next one (the
          // lanes' list indices increase, so only the last lane's needs the check).
          if (ka[b][W - 1] + 1 < listed) {
            transpose_records([&](int j) { return quad_at(history, ka[b][j]); }, q);
            s.shear = {q[0], q[1], q[2]};
          } else {
            for (int j = 0; j < W; ++j) lanes::set(s.shear, j, history[ka[b][j]]);
          }
        }
        const std::uint32_t* ja = ia[b];
        const std::uint32_t* jb = ib[b];
        transpose_records([&](int j) { return quad_at(x, ja[j]); }, q);
        const Vec3T<Lanes> xa{q[0], q[1], q[2]};
        transpose_records([&](int j) { return quad_at(x, jb[j]); }, q);
        s.dx = xa - Vec3T<Lanes>{q[0], q[1], q[2]};
        transpose_records([&](int j) { return quad_at(v, ja[j]); }, q);
        const Vec3T<Lanes> va{q[0], q[1], q[2]};
        transpose_records([&](int j) { return quad_at(v, jb[j]); }, q);
        s.v_rel = va - Vec3T<Lanes>{q[0], q[1], q[2]};
        if constexpr (kTangential) {
          transpose_records([&](int j) { return quad_at(w, ja[j]); }, q);
          s.wa = {q[0], q[1], q[2]};
          transpose_records([&](int j) { return quad_at(w, jb[j]); }, q);
          s.wb = {q[0], q[1], q[2]};
        }
        if constexpr (Uniform) {
          if (uniform->frozen_by_index) {
            s.inv_ma = inverse_masses_by_index(ja, *uniform);
            s.inv_mb = inverse_masses_by_index(jb, *uniform);
            continue;
          }
        }
        for (int j = 0; j < W; ++j) {
          s.inv_ma[j] = inv_mass[ja[j]];
          s.inv_mb[j] = inv_mass[jb[j]];
          if constexpr (!Uniform) s.ra[j] = radius[ja[j]], s.rb[j] = radius[jb[j]];
        }
        continue;
        }
      }
      if constexpr (std::is_same_v<T, SingleLanes>) {
        if (std::max(ia[b][W - 1], largest(ib[b], W)) + 1 < n_grains) {
          // Each half of the float lanes from a transpose in double lanes, then rounded; positions as
          // b's relative to a's, taken in double.
          auto load = [&](const Vec3* a, const std::uint32_t* index, Lanes out[2][4]) __attribute__((always_inline)) {
            transpose_records([&](int j) { return quad_at(a, index[j]); }, out[0]);
            transpose_records([&](int j) { return quad_at(a, index[kLanes + j]); }, out[1]);
          };
          auto set = [](Vec3T<T>& out, const Lanes in[2][4]) __attribute__((always_inline)) {
            out = {rounded(in[0][0], in[1][0]), rounded(in[0][1], in[1][1]), rounded(in[0][2], in[1][2])};
          };
          Lanes qa[2][4], qb[2][4];
          load(x, ia[b], qa);
          load(x, ib[b], qb);
          for (int h = 0; h < 2; ++h)
            for (int c = 0; c < 3; ++c) qb[h][c] = qb[h][c] - qa[h][c];
          Vec3T<T> xb, va, vb;
          set(xb, qb);
          s.dx = Vec3T<T>{} - xb;  // a's position is the origin
          load(v, ia[b], qa);
          set(va, qa);
          load(v, ib[b], qb);
          set(vb, qb);
          s.v_rel = va - vb;
          if constexpr (kTangential) {
            load(w, ia[b], qa);
            set(s.wa, qa);
            load(w, ib[b], qb);
            set(s.wb, qb);
          }
          for (int j = 0; j < W; ++j) {
            lanes::set(s.inv_ma, j, inv_mass[ia[b][j]]);
            lanes::set(s.inv_mb, j, inv_mass[ib[b][j]]);
            if constexpr (!Uniform) lanes::set(s.ra, j, radius[ia[b][j]]), lanes::set(s.rb, j, radius[ib[b][j]]);
            if constexpr (Law::has_history) lanes::set(s.shear, j, history[ka[b][j]]);
          }
          continue;
        }
      }
      Vec3T<T> xa, xb, va, vb;
      for (int j = 0; j < W; ++j) {  // spare lanes of the last batch repeat its last contact
        const std::size_t c = c0 + static_cast<std::size_t>(std::min(j, live - 1));
        const std::uint32_t k = contacts.pair[c], i = first[k], m = second[k];
        ka[b][j] = k;
        ia[b][j] = i;
        ib[b][j] = m;
        if constexpr (std::is_same_v<T, SingleLanes>) {  // positions relative to a, in double
          lanes::set(xa, j, Vec3{});
          lanes::set(xb, j, x[m] - x[i]);
        } else {
          lanes::set(xa, j, x[i]);
          lanes::set(xb, j, x[m]);
        }
        lanes::set(va, j, v[i]);
        lanes::set(vb, j, v[m]);
        if constexpr (!Uniform) {
          lanes::set(s.ra, j, radius[i]);
          lanes::set(s.rb, j, radius[m]);
        }
        lanes::set(s.inv_ma, j, inv_mass[i]);
        lanes::set(s.inv_mb, j, inv_mass[m]);
        if constexpr (kTangential) {
          lanes::set(s.wa, j, w[i]);
          lanes::set(s.wb, j, w[m]);
        }
        if constexpr (Law::has_history) lanes::set(s.shear, j, history[k]);
      }
      s.dx = xa - xb;
      s.v_rel = va - vb;
    }
    if constexpr (!std::is_same_v<T, Lanes>) {  // one contact, or float lanes: batch by batch (see above)
      for (int b = 0; b < batches; ++b) result[b] = evaluate_pair<T>(law, state[b], dt, tally, Uniform ? uniform : nullptr);
    } else {  // each step over the chunk's batches before the next (see above)
      const UniformGrains* u = Uniform ? uniform : nullptr;
      for (int b = 0; b < batches; ++b) distance[b] = pair_distance(state[b]);
      for (int b = 0; b < batches; ++b) geometry[b] = pair_geometry<T, kTangential>(state[b], distance[b], u);
      for (int b = 0; b < batches; ++b) before[b] = law.prepare(geometry[b].kin, state[b].shear);
      for (int b = 0; b < batches; ++b) trial[b] = law.trial(geometry[b].kin, state[b].shear, before[b], dt, tally);
      for (int b = 0; b < batches; ++b) result[b] = pair_result<T>(law, geometry[b], state[b], before[b], trial[b], dt, tally, Uniform);
    }
    // The largest overlap is noted contact by contact only in a chunk where some lane may exceed it
    // (rare once a step's first contacts are noted): a contact within the largest at the chunk's
    // start stays within it at its turn, so these notes give what noting every contact gives.
    bool may_exceed = false;
    for (int b = 0; b < batches; ++b) may_exceed |= any_exceeds(result[b].overlap_ratio, local.max_overlap_ratio);
    for (int b = 0; b < batches; ++b) {
      const std::size_t c0 = chunk0 + static_cast<std::size_t>(b) * W;
      const int live = static_cast<int>(std::min<std::size_t>(W, n_contacts - c0));
      const PairResult<T>& out = result[b];
      auto apply = [&](int j) __attribute__((always_inline)) {
        const Vec3 force = lanes::get(out.force, j);
        f[ia[b][j]] += force;
        f[ib[b][j]] -= force;
        if constexpr (kTangential) {
          t[ia[b][j]] -= lanes::get(out.torque_a, j);
          t[ib[b][j]] -= lanes::get(Uniform ? out.torque_a : out.torque_b, j);  // the same with uniform grains
        }
        if constexpr (Law::has_history) history[ka[b][j]] = lanes::get(state[b].shear, j);
      };
      if (live == W) {
#pragma GCC unroll 8
        for (int j = 0; j < W; ++j) apply(j);
      } else {
        for (int j = 0; j < live; ++j) apply(j);
      }
      if (may_exceed)
        for (int j = 0; j < live; ++j) local.note(lanes::get(out.overlap_ratio, j), ia[b][j], ib[b][j], -1);
    }
  }
  local.contacts = static_cast<long>(n_contacts);
  stats.merge(local);
}

//
// With `uniform` (lanes only: the one-contact reference always gathers everything) the radii are not
// gathered; see UniformGrains.
template <class T, class Law, class Tally = contact::NoEnergyTally>
void contact_forces(const Law& law, ParticleStore& p, NeighborList& nl, const ContactScratch& contacts,
                    std::size_t n_contacts, double dt, ContactStats& stats, Tally* tally = nullptr,
                    const UniformGrains* uniform = nullptr) {
  if (uniform) {
    const UniformGrains u = *uniform;  // a local: the kernel then knows it is there
    contact_forces_of<T, true>(law, p, nl, contacts, n_contacts, dt, stats, tally, &u);
  } else {
    contact_forces_of<T, false>(law, p, nl, contacts, n_contacts, dt, stats, tally, nullptr);
  }
}

// Both passes: T = Lanes in the step loop, T = double as the one-contact reference (and with a tally).
template <class T, class Law, class Tally = contact::NoEnergyTally>
void pair_forces(const Law& law, ParticleStore& p, NeighborList& nl, double dt, ContactStats& stats,
                 ContactScratch& scratch, Tally* tally = nullptr) {
  const UniformGrains* uniform = nullptr;
  if constexpr (!std::is_same_v<T, double>) {
    const auto& u = find_uniform(p, nl, scratch);
    if (u) uniform = &*u;
  }
  std::size_t n = 0;
  if constexpr (!std::is_same_v<T, double>) {  // pass 1 is in double whatever the law's lanes
    n = find_contacts_in_lanes<Law::has_history>(p, nl, scratch, uniform);
  } else {
    n = find_contacts<Law::has_history>(p, nl, scratch);
  }
  contact_forces<T>(law, p, nl, scratch, n, dt, stats, tally, uniform);
}

}  // namespace dem
