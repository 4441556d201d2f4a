#include "particles/particle_store.hpp"

#include <algorithm>
#include <stdexcept>

namespace dem {

void ParticleStore::reserve(std::size_t n) {
  for (auto* col : {&x, &v, &w, &f, &t, &x_ref}) col->reserve(n);
  for (auto* col : {&radius, &inv_mass, &inv_inertia, &mass}) col->reserve(n);
  id.reserve(n);
  family.reserve(n);
}

void ParticleStore::add(const Vec3& position, const Vec3& velocity, double diameter, Family fam,
                        std::uint32_t grain_id) {
  if (is_frozen(fam) && n_frozen != size())
    throw std::logic_error("ParticleStore::add: frozen grains must precede mobile ones");
  const double m = grain_mass(diameter);
  x.push_back(position);
  v.push_back(velocity);
  w.push_back({});
  f.push_back({});
  t.push_back({});
  x_ref.push_back(position);
  radius.push_back(0.5 * diameter);
  mass.push_back(m);
  // A frozen grain moves on a prescribed path, as a wall does: contacts see it as infinitely heavy,
  // so m_eff = m_mobile (LAMMPS's convention for frozen grains; the paper's model).
  inv_mass.push_back(is_frozen(fam) ? 0.0 : 1.0 / m);
  inv_inertia.push_back(is_frozen(fam) ? 0.0 : 1.0 / grain_inertia(m, diameter));
  id.push_back(grain_id);
  family.push_back(fam);
  for (auto& col : wall_shear) col.push_back({});
  if (is_frozen(fam)) ++n_frozen;
}

namespace {
template <class T>
void apply_order(std::vector<T>& col, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = col[order[k]];
  col.swap(out);
}
template <class T>
void apply_keep(std::vector<T>& col, const std::vector<bool>& keep) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < col.size(); ++i)
    if (keep[i]) col[k++] = col[i];
  col.resize(k);
}
}  // namespace

void ParticleStore::permute(const std::vector<std::uint32_t>& order) {
  if (order.size() != size()) throw std::logic_error("ParticleStore::permute: wrong order size");
  if (n_ghost != 0) throw std::logic_error("ParticleStore::permute: strip the ghosts first");
  for (auto* col : {&x, &v, &w, &f, &t, &x_ref}) apply_order(*col, order);
  for (auto* col : {&radius, &inv_mass, &inv_inertia, &mass}) apply_order(*col, order);
  apply_order(id, order);
  apply_order(family, order);
  for (auto& col : wall_shear) apply_order(col, order);
}

void ParticleStore::remove_if_not(const std::vector<bool>& keep) {
  std::size_t frozen_kept = 0;
  std::size_t ghosts_kept = 0;
  for (std::size_t i = 0; i < n_frozen; ++i) frozen_kept += keep[i] ? 1 : 0;
  for (std::size_t i = n_local(); i < size(); ++i) ghosts_kept += keep[i] ? 1 : 0;
  for (auto* col : {&x, &v, &w, &f, &t, &x_ref}) apply_keep(*col, keep);
  for (auto* col : {&radius, &inv_mass, &inv_inertia, &mass}) apply_keep(*col, keep);
  apply_keep(id, keep);
  apply_keep(family, keep);
  for (auto& col : wall_shear) apply_keep(col, keep);
  n_frozen = frozen_kept;
  n_ghost = ghosts_kept;
}

void ParticleStore::append_copy(const ParticleStore& src, std::size_t i) {
  for (auto col : {&ParticleStore::x, &ParticleStore::v, &ParticleStore::w, &ParticleStore::f, &ParticleStore::t, &ParticleStore::x_ref})
    (this->*col).push_back((src.*col)[i]);
  for (auto col : {&ParticleStore::radius, &ParticleStore::inv_mass, &ParticleStore::inv_inertia, &ParticleStore::mass})
    (this->*col).push_back((src.*col)[i]);
  id.push_back(src.id[i]);
  family.push_back(src.family[i]);
  if (wall_shear.size() != src.wall_shear.size()) wall_shear.assign(src.wall_shear.size(), std::vector<Vec3>(size() - 1));
  for (std::size_t s = 0; s < wall_shear.size(); ++s) wall_shear[s].push_back(src.wall_shear[s][i]);
}

void ParticleStore::strip_ghosts() {
  const std::size_t n = n_local();
  for (auto* col : {&x, &v, &w, &f, &t, &x_ref}) col->resize(n);
  for (auto* col : {&radius, &inv_mass, &inv_inertia, &mass}) col->resize(n);
  id.resize(n);
  family.resize(n);
  for (auto& col : wall_shear) col.resize(n);
  n_ghost = 0;
}

void ParticleStore::enable_wall_history(int slots) {
  wall_shear.assign(static_cast<std::size_t>(slots), std::vector<Vec3>(size()));
}

double ParticleStore::max_radius() const {
  return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}

}  // namespace dem
