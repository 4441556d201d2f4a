#include "parallel/grain_records.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace dem::records {

namespace {
constexpr std::size_t kFixedSize = 6 * 3 + 4 + 2;  // x v w f t x_ref, radius inv_mass inv_inertia mass, id family
void put(std::vector<double>& out, const Vec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); }
Vec3 get(const double* d) { return {d[0], d[1], d[2]}; }
}  // namespace

std::size_t grain_size(std::size_t wall_slots) { return kFixedSize + 3 * wall_slots; }

void pack_grain(const ParticleStore& p, std::size_t i, std::vector<double>& out) {
  for (const auto* col : {&p.x, &p.v, &p.w, &p.f, &p.t, &p.x_ref}) put(out, (*col)[i]);
  out.insert(out.end(), {p.radius[i], p.inv_mass[i], p.inv_inertia[i], p.mass[i], static_cast<double>(p.id[i]),
                         static_cast<double>(p.family[i])});
  for (const auto& col : p.wall_shear) put(out, col[i]);
}

void unpack_grains(const double* data, std::size_t n, std::size_t wall_slots, ParticleStore& p) {
  if (p.wall_shear.size() != wall_slots) {
    if (p.size() != 0) throw std::logic_error("unpack_grains: wall-history columns differ");
    p.wall_shear.assign(wall_slots, {});
  }
  const std::size_t size = grain_size(wall_slots);
  for (std::size_t k = 0; k < n; ++k) {
    const double* d = data + k * size;
    std::vector<Vec3>* cols[] = {&p.x, &p.v, &p.w, &p.f, &p.t, &p.x_ref};
    for (std::size_t c = 0; c < 6; ++c) cols[c]->push_back(get(d + 3 * c));
    d += 18;
    p.radius.push_back(d[0]);
    p.inv_mass.push_back(d[1]);
    p.inv_inertia.push_back(d[2]);
    p.mass.push_back(d[3]);
    p.id.push_back(static_cast<std::uint32_t>(d[4]));
    p.family.push_back(static_cast<Family>(static_cast<int>(d[5])));
    d += 6;
    for (std::size_t s = 0; s < wall_slots; ++s) p.wall_shear[s].push_back(get(d + 3 * s));
  }
}

void pack_motion(const ParticleStore& p, std::size_t i, std::vector<double>& out) {
  put(out, p.x[i]);
  put(out, p.v[i]);
  put(out, p.w[i]);
}

void unpack_motion(const double* d, ParticleStore& p, std::size_t i) {
  p.x[i] = get(d);
  p.v[i] = get(d + 3);
  p.w[i] = get(d + 6);
}

void pack_history(const HistoryEntry& e, std::vector<double>& out) {
  out.insert(out.end(), {static_cast<double>(e.key >> 32), static_cast<double>(e.key & 0xffffffffu), e.shear.x,
                         e.shear.y, e.shear.z});
}

HistoryEntry unpack_history(const double* d) {
  const auto hi = static_cast<std::uint64_t>(d[0]), lo = static_cast<std::uint64_t>(d[1]);
  return {(hi << 32) | lo, {d[2], d[3], d[4]}};
}

void sort_unique(std::vector<HistoryEntry>& entries) {
  std::stable_sort(entries.begin(), entries.end(), [](const HistoryEntry& a, const HistoryEntry& b) { return a.key < b.key; });
  entries.erase(std::unique(entries.begin(), entries.end(), [](const HistoryEntry& a, const HistoryEntry& b) { return a.key == b.key; }),
                entries.end());
}

void merge(ParticleStore& p, const ParticleStore& incoming) {
  if (p.n_ghost || incoming.n_ghost) throw std::logic_error("records::merge: stores with ghosts");
  if (incoming.size() == 0) return;
  ParticleStore out;
  out.wall_shear.assign(std::max(p.wall_shear.size(), incoming.wall_shear.size()), {});
  out.reserve(p.size() + incoming.size());
  auto take = [&](const ParticleStore& s, bool frozen) {
    for (std::size_t i = 0; i < s.size(); ++i)
      if (is_frozen(s.family[i]) == frozen) out.append_copy(s, i);
  };
  take(p, true);
  take(incoming, true);
  out.n_frozen = out.size();
  take(p, false);
  take(incoming, false);
  p = std::move(out);
}

ParticleStore by_id(const ParticleStore& p) {
  std::vector<std::uint32_t> order(p.n_local());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const bool fa = is_frozen(p.family[a]), fb = is_frozen(p.family[b]);
    return fa != fb ? fa : p.id[a] < p.id[b];
  });
  ParticleStore out;
  out.wall_shear.assign(p.wall_shear.size(), {});
  out.reserve(order.size());
  for (const std::uint32_t i : order) {
    out.append_copy(p, i);
    if (is_frozen(p.family[i])) ++out.n_frozen;
  }
  return out;
}

}  // namespace dem::records
