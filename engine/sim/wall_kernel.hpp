// Grain-wall contact forces of one ContactLaw composition, for the candidates of one wall: which of
// them touch (the wall's own test, one by one, giving the normal and the overlap), then the law for
// the touching ones — T = Lanes: kLanes contacts per batch, in chunks of batches gathered, evaluated
// step by step and scattered; T = double: one at a time (the reference, and with an energy tally).
// The same IEEE operations per contact either way (evaluate_wall), and each grain meets a wall once,
// so the order of the scatters changes no sum: both give the same bits; tests check it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "contact/contact_law.hpp"
#include "core/lane_transpose.hpp"
#include "core/lanes.hpp"
#include "particles/particle_store.hpp"
#include "sim/contact_stats.hpp"
#include "sim/pair_kernel.hpp"  // lanes::count, lanes::set, lanes::get, quad_at, largest

namespace dem {

// A candidate that touches the wall: the grain, the wall's normal (towards the grain) and the overlap
// (n and overlap: four consecutive doubles, one record for the lanes' transpose).
struct WallTouch {
  std::uint32_t i;
  Vec3 n;
  double overlap;
};
static_assert(offsetof(WallTouch, overlap) == offsetof(WallTouch, n) + sizeof(Vec3), "n, overlap: one record");

// A grain's state against the wall (of W contacts in lanes), and what the contact gives it.
template <class T>
struct WallState {
  Vec3T<T> n, v, w, shear;
  T overlap, radius, mass;
};
template <class T>
struct WallResult {
  Vec3T<T> force, torque;  // the torque is subtracted from the grain's
  T overlap_ratio;
};

// A wall is a grain of infinite radius and mass: d = d_i and m_eff = m_i; the contact point lies on the
// wall surface, at R_i - delta from the centre. With `uniform` (lanes only), s.radius and s.mass are
// not read: they are the uniform grains' (and overlap / d = overlap when d = 1, exactly).
// In steps as a grain pair's (sim/pair_kernel.hpp): wall_geometry, the law's prepare, trial and finish,
// then wall_result's torque; evaluate_wall runs them in order for one batch.
template <class T>
struct WallGeometry {
  contact::PairKinematics<T> kin;
  T arm;
};
template <class T, bool Tangential>
[[gnu::always_inline]] inline WallGeometry<T> wall_geometry(const WallState<T>& s, const UniformGrains* uniform) {
  WallGeometry<T> g;
  contact::PairKinematics<T>& kin = g.kin;
  kin.n = s.n;
  kin.overlap = s.overlap;
  if (uniform) {
    kin.overlap_ratio = uniform->unit_diameter ? s.overlap : s.overlap / constant<T>(2.0 * uniform->radius);
    kin.m_eff = constant<T>(uniform->mass);
  } else {
    kin.overlap_ratio = s.overlap / (2.0 * s.radius);
    kin.m_eff = s.mass;
  }
  kin.v_n = dot(s.v, kin.n);
  g.arm = (uniform ? constant<T>(uniform->radius) : s.radius) - s.overlap;
  if constexpr (Tangential) kin.v_t = s.v - kin.v_n * kin.n - g.arm * cross(s.w, kin.n);
  return g;
}

// The law's finish (s.shear is updated in place) and the torque.
template <class T, class Law, class Tally>
[[gnu::always_inline]] inline WallResult<T> wall_result(const Law& law, const WallGeometry<T>& g, WallState<T>& s, const T& before,
                                                        const typename Law::template TrialOf<T>& trial, double dt, Tally* tally) {
  const contact::ContactForce<T> cf = law.finish(g.kin, s.shear, before, trial, dt, tally);
  WallResult<T> out;
  out.force = cf.force;
  out.overlap_ratio = g.kin.overlap_ratio;
  if constexpr (Law::tangential_type::active) out.torque = g.arm * cross(g.kin.n, cf.tangential);
  return out;
}

template <class T, class Law, class Tally>
[[gnu::always_inline]] inline WallResult<T> evaluate_wall(const Law& law, WallState<T>& s, double dt, Tally* tally,
                                                          const UniformGrains* uniform = nullptr) {
  const WallGeometry<T> g = wall_geometry<T, Law::tangential_type::active>(s, uniform);
  const T before = law.prepare(g.kin, s.shear);
  const auto trial = law.trial(g.kin, s.shear, before, dt, tally);
  return wall_result<T>(law, g, s, before, trial, dt, tally);
}

// One wall's contacts among `candidates` (mobile grains that may touch it); a candidate that does not
// touch loses its wall history. `touching` is scratch. slot: the wall's history column and its
// number in the stats.
template <class T, bool Uniform, class Law, class Wall, class Tally>
void wall_forces_of(const Law& law, ParticleStore& p, const Wall& wall, int slot, const std::vector<std::uint32_t>& candidates,
                    double dt, ContactStats& stats, std::vector<WallTouch>& touching, Tally* tally, const UniformGrains* uniform) {
  static_assert(!Tally::active || std::is_same_v<T, double>, "energy tallies are one contact at a time");
  constexpr int W = lanes::count<T>;
  Vec3* history = Law::has_history ? p.wall_shear[static_cast<std::size_t>(slot)].data() : nullptr;
  if (touching.size() < candidates.size()) touching.resize(candidates.size());  // the first n_touching are this step's
  std::size_t n_touching = 0;
  for (const std::uint32_t i : candidates) {
    WallTouch& c = touching[n_touching];
    c.i = i;
    if (wall.touches(p.x[i], p.radius[i], c.n, c.overlap)) ++n_touching;
    else if constexpr (Law::has_history) history[i] = Vec3{};
  }
  // In lanes, kChunk batches at a time: gather them, evaluate them step by step, scatter them (as pass 2
  // does, sim/pair_kernel.hpp).
  constexpr int kChunk = std::is_same_v<T, double> ? 1 : 8;
  constexpr std::size_t kPerChunk = static_cast<std::size_t>(W) * kChunk;
  std::uint32_t grain[kChunk][W];
  WallState<T> state[kChunk];
  WallGeometry<T> geometry[kChunk];
  T before[kChunk];
  typename Law::template TrialOf<T> trial[kChunk];
  WallResult<T> result[kChunk];
  for (std::size_t chunk0 = 0; chunk0 < n_touching; chunk0 += kPerChunk) {
    const int batches = static_cast<int>((std::min(kPerChunk, n_touching - chunk0) + W - 1) / W);
    for (int b = 0; b < batches; ++b) {
      const std::size_t c0 = chunk0 + static_cast<std::size_t>(b) * W;
      const int live = static_cast<int>(std::min<std::size_t>(W, n_touching - c0));
      WallState<T>& s = state[b];
      for (int j = 0; j < W; ++j) grain[b][j] = touching[c0 + static_cast<std::size_t>(std::min(j, live - 1))].i;
      // A full batch in Lanes loads each record with one vector load and a transpose (core/lane_transpose.hpp):
      // a touch's normal and overlap are four consecutive doubles, and a grain's v, w and history are
      // each a Vec3 and the next one's first double (quad_at), so not with the store's last grain.
      bool in_vectors = false;
      if constexpr (std::is_same_v<T, Lanes>) {
        in_vectors = live == W && std::size_t{largest(grain[b], W)} + 1 < p.size();
        if (in_vectors) {
          Lanes q[4];
          transpose_records([&](int j) { return load_quad(&touching[c0 + static_cast<std::size_t>(j)].n); }, q);
          s.n = {q[0], q[1], q[2]};
          s.overlap = q[3];
          transpose_records([&](int j) { return quad_at(p.v.data(), grain[b][j]); }, q);
          s.v = {q[0], q[1], q[2]};
          if constexpr (Law::tangential_type::active) {
            transpose_records([&](int j) { return quad_at(p.w.data(), grain[b][j]); }, q);
            s.w = {q[0], q[1], q[2]};
          }
          if constexpr (Law::has_history) {
            transpose_records([&](int j) { return quad_at(history, grain[b][j]); }, q);
            s.shear = {q[0], q[1], q[2]};
          }
          if constexpr (!Uniform)
            for (int j = 0; j < W; ++j) s.radius[j] = p.radius[grain[b][j]], s.mass[j] = p.mass[grain[b][j]];
        }
      }
      if (!in_vectors) {
        for (int j = 0; j < W; ++j) {  // spare lanes of the last batch repeat its last contact
          const WallTouch& c = touching[c0 + static_cast<std::size_t>(std::min(j, live - 1))];
          lanes::set(s.n, j, c.n);
          lanes::set(s.overlap, j, c.overlap);
          if constexpr (!Uniform) {
            lanes::set(s.radius, j, p.radius[c.i]);
            lanes::set(s.mass, j, p.mass[c.i]);
          }
          lanes::set(s.v, j, p.v[c.i]);
          if constexpr (Law::tangential_type::active) lanes::set(s.w, j, p.w[c.i]);
          if constexpr (Law::has_history) lanes::set(s.shear, j, history[c.i]);
        }
      }
    }
    const UniformGrains* u = Uniform ? uniform : nullptr;
    if constexpr (std::is_same_v<T, double>) {
      result[0] = evaluate_wall<T>(law, state[0], dt, tally, u);
    } else {
      for (int b = 0; b < batches; ++b) geometry[b] = wall_geometry<T, Law::tangential_type::active>(state[b], u);
      for (int b = 0; b < batches; ++b) before[b] = law.prepare(geometry[b].kin, state[b].shear);
      for (int b = 0; b < batches; ++b) trial[b] = law.trial(geometry[b].kin, state[b].shear, before[b], dt, tally);
      for (int b = 0; b < batches; ++b) result[b] = wall_result<T>(law, geometry[b], state[b], before[b], trial[b], dt, tally);
    }
    for (int b = 0; b < batches; ++b) {
      const std::size_t c0 = chunk0 + static_cast<std::size_t>(b) * W;
      const int live = static_cast<int>(std::min<std::size_t>(W, n_touching - c0));
      const WallResult<T>& out = result[b];
      for (int j = 0; j < live; ++j) {
        const std::uint32_t i = grain[b][j];
        p.f[i] += lanes::get(out.force, j);
        if constexpr (Law::tangential_type::active) p.t[i] -= lanes::get(out.torque, j);
        if constexpr (Law::has_history) history[i] = lanes::get(state[b].shear, j);
        stats.note(lanes::get(out.overlap_ratio, j), i, 0, slot);
      }
    }
  }
}

// With `uniform` (lanes only) radii and masses are not gathered.
template <class T, class Law, class Wall, class Tally = contact::NoEnergyTally>
void wall_forces(const Law& law, ParticleStore& p, const Wall& wall, int slot, const std::vector<std::uint32_t>& candidates,
                 double dt, ContactStats& stats, std::vector<WallTouch>& touching, Tally* tally = nullptr,
                 const UniformGrains* uniform = nullptr) {
  if (uniform) {
    const UniformGrains u = *uniform;  // a local: the kernel then knows it is there
    wall_forces_of<T, true>(law, p, wall, slot, candidates, dt, stats, touching, tally, &u);
  } else {
    wall_forces_of<T, false>(law, p, wall, slot, candidates, dt, stats, touching, tally, nullptr);
  }
}

}  // namespace dem
