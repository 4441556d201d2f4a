// Grains as a structure of arrays. Frozen grains occupy the leading range [0, n_frozen) so the integrator
// runs over one contiguous mobile range; the order within each range may be permuted (spatial sorting),
// so anything that must survive a permutation is keyed by `id`, never by index. In a run shared among
// processes (sim/domain.hpp) the last n_ghost entries are ghosts: copies of grains other processes own,
// which contacts see but the integrator and the measurements skip.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/vec3.hpp"
#include "particles/family.hpp"

namespace dem {

// Mass of a sphere of diameter d in reduced units where a d = 1 grain has m = 1 (density 6/pi).
inline double grain_mass(double diameter) { return diameter * diameter * diameter; }
// Solid sphere: I = (2/5) m R^2 = m d^2 / 10.
inline double grain_inertia(double mass, double diameter) { return 0.1 * mass * diameter * diameter; }

struct ParticleStore {
  std::vector<Vec3> x, v, w;       // position, velocity, angular velocity
  std::vector<Vec3> f, t;          // force, torque (accumulated each step)
  std::vector<Vec3> x_ref;         // frozen_rotating: position at drive angle 0; unused otherwise
  std::vector<double> radius, inv_mass, inv_inertia, mass;  // inv_mass = inv_inertia = 0 for frozen grains
  std::vector<std::uint32_t> id;
  std::vector<Family> family;
  // Tangential history of grain-wall contacts, one column per wall slot (see walls/wall_set.hpp);
  // empty unless the scene has friction, so frictionless scenes store nothing.
  std::vector<std::vector<Vec3>> wall_shear;
  std::size_t n_frozen = 0;        // grains [0, n_frozen) are frozen
  std::size_t n_ghost = 0;         // grains [n_local(), size()) are ghosts (0 in a serial run)

  std::size_t size() const { return x.size(); }
  std::size_t n_local() const { return size() - n_ghost; }
  std::size_t n_mobile() const { return n_local() - n_frozen; }

  // Appends a grain. Frozen grains must all be added before the first mobile one.
  void add(const Vec3& position, const Vec3& velocity, double diameter, Family fam, std::uint32_t grain_id);
  void reserve(std::size_t n);
  // Reorders every column by `order` (new index k takes old index order[k]). `order` must keep the
  // frozen range in front; the store must hold no ghosts.
  void permute(const std::vector<std::uint32_t>& order);
  // Removes the grains for which keep[i] is false, preserving order. Ids are kept (not renumbered).
  void remove_if_not(const std::vector<bool>& keep);
  // Appends a copy of grain i of `src`, every column (histories included), with no ordering check: the
  // caller restores the frozen-first order or marks the copy as a ghost.
  void append_copy(const ParticleStore& src, std::size_t i);
  // Drops the ghosts.
  void strip_ghosts();
  double max_radius() const;
  // Allocates (zeroed) wall-history columns for `slots` walls.
  void enable_wall_history(int slots);
};

}  // namespace dem
