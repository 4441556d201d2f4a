// Grains and contact histories as flat runs of doubles, the form in which they travel between
// processes (mpi/mpi_domain.cpp). A grain record holds every column of the store, histories included,
// so a grain handed to another process continues exactly as it would have.
#pragma once

#include <vector>

#include "neighbor/neighbor_list.hpp"
#include "particles/particle_store.hpp"

namespace dem::records {

// Doubles per grain record of a store with `wall_slots` wall-history columns.
std::size_t grain_size(std::size_t wall_slots);
void pack_grain(const ParticleStore& p, std::size_t i, std::vector<double>& out);
// Appends n records from `data` to p with no ordering check (see ParticleStore::append_copy).
void unpack_grains(const double* data, std::size_t n, std::size_t wall_slots, ParticleStore& p);

// The motion a ghost copies from its owner every step: position, velocity, spin.
constexpr std::size_t kMotionSize = 9;
void pack_motion(const ParticleStore& p, std::size_t i, std::vector<double>& out);
void unpack_motion(const double* data, ParticleStore& p, std::size_t i);

constexpr std::size_t kHistorySize = 5;  // key (two 32-bit halves) and shear
void pack_history(const HistoryEntry& e, std::vector<double>& out);
HistoryEntry unpack_history(const double* data);
// Sorts by key and keeps one entry per key (the first; copies of a pair's history agree to the bit,
// see neighbor/neighbor_list.cpp).
void sort_unique(std::vector<HistoryEntry>& entries);

// `incoming` merged into `p`: frozen grains (p's, then incoming's) before mobile ones. No ghosts.
void merge(ParticleStore& p, const ParticleStore& incoming);
// The grains in canonical order: frozen first, each range by id.
ParticleStore by_id(const ParticleStore& p);

}  // namespace dem::records
