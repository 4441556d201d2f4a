// The step's hot parts one by one on one settled, driven pack of the split-bottom cell (R_s = 10 d,
// H = 0.9 R_s, ~5,900 grains; the scene of bench/compare-lammps): the neighbour-list build, the spatial
// sort, pass 1 (which listed pairs touch) one pair at a time and in lanes, pass 2 (the contact law) in lanes and one contact at a time, and the whole
// force field. Positions are frozen, so each pass sees the same contacts every call.
// Run: build/bin/bench_kernel_passes --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "scene/cell_run.hpp"
#include "sim/pair_kernel.hpp"

namespace {

using namespace dem;
using PaperLaw = contact::ContactLaw<contact::HertzNormal, contact::ViscousNormalDamping, contact::CoulombSpring<false>>;

struct Scene {
  Simulation sim;
  PaperLaw law;
};

Scene& scene() {
  static Scene s = [] {
    scene::CellConfig c;
    c.split_radius = 10.0;
    c.outer_radius = 1.3018 * 10.0;
    c.fill_height = 9.0;
    c.dt = 5e-4;  // settling only; the passes below use the paper's 1e-4
    Simulation sim = scene::build_cell(c);
    sim.start_drive(c.omega);
    sim.run(2000);
    const contact::ContactParams k;
    return Scene{std::move(sim), PaperLaw{{k.k_n}, {k.gamma_n}, {k.k_t, 0.0, k.mu}}};
  }();
  return s;
}

void per_grain(benchmark::State& state, std::size_t grains, std::size_t pairs, long contacts) {
  state.counters["grains"] = static_cast<double>(grains);
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["contacts"] = static_cast<double>(contacts);
  state.counters["grains_per_s"] = benchmark::Counter(static_cast<double>(grains), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_neighbor_build(benchmark::State& state) {
  const Simulation& sim = scene().sim;
  NeighborList nl(sim.params().skin, true);
  for (auto _ : state) {
    nl.build(sim.particles());
    benchmark::DoNotOptimize(nl.second().data());
  }
  per_grain(state, sim.particles().size(), nl.size(), sim.last_contacts().contacts);
}

template <bool InLanes>
void BM_find_contacts(benchmark::State& state) {
  const Simulation& sim = scene().sim;
  NeighborList nl(sim.params().skin, true);
  nl.restore(sim.neighbors().state());
  ContactScratch scratch;
  const auto uniform = uniform_grains(sim.particles());
  std::size_t n = 0;
  for (auto _ : state) {
    if constexpr (InLanes) n = find_contacts_in_lanes<true>(sim.particles(), nl, scratch, uniform ? &*uniform : nullptr);
    else n = find_contacts<true>(sim.particles(), nl, scratch);
    benchmark::DoNotOptimize(scratch.pair.data());
  }
  per_grain(state, sim.particles().size(), nl.size(), static_cast<long>(n));
}

template <class T>
void BM_contact_forces(benchmark::State& state) {
  const Simulation& sim = scene().sim;
  ParticleStore p = sim.particles();
  NeighborList nl(sim.params().skin, true);
  nl.restore(sim.neighbors().state());
  ContactScratch scratch;
  const std::size_t n = find_contacts<true>(p, nl, scratch);
  const auto uniform = uniform_grains(p);
  ContactStats stats;
  for (auto _ : state) {
    if constexpr (std::is_same_v<T, Lanes>) contact_forces<T>(scene().law, p, nl, scratch, n, 1e-4, stats, static_cast<contact::NoEnergyTally*>(nullptr), uniform ? &*uniform : nullptr);
    else contact_forces<T>(scene().law, p, nl, scratch, n, 1e-4, stats);
    benchmark::DoNotOptimize(p.f.data());
  }
  per_grain(state, p.size(), nl.size(), static_cast<long>(n));
  state.counters["contacts_per_s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_force_field(benchmark::State& state) {
  const Simulation& sim = scene().sim;
  ParticleStore p = sim.particles();
  NeighborList nl(sim.params().skin, true);
  nl.restore(sim.neighbors().state());
  ContactStats stats;
  for (auto _ : state) {
    stats.reset();
    sim.forces().compute(p, nl, 1e-4, stats);
    benchmark::DoNotOptimize(p.f.data());
  }
  per_grain(state, p.size(), nl.size(), stats.contacts);
}

BENCHMARK(BM_neighbor_build);
BENCHMARK(BM_find_contacts<false>)->Name("BM_find_contacts_one_by_one");
BENCHMARK(BM_find_contacts<true>)->Name("BM_find_contacts_lanes");
BENCHMARK(BM_contact_forces<Lanes>)->Name("BM_contact_forces_lanes");
BENCHMARK(BM_contact_forces<double>)->Name("BM_contact_forces_one_by_one");
BENCHMARK(BM_force_field);

}  // namespace

BENCHMARK_MAIN();
