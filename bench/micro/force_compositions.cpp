// What each physical effect costs in the force loop: ForceField::compute for every contact-law
// composition on one and the same settled, driven pack (R_s = 6 d, H = 4 d, ~1,200 grains).
// Run: build/bin/bench_force_compositions --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "scene/cell_run.hpp"

namespace {

using namespace dem;

struct Pack {
  ParticleStore particles;
  SimulationParams params;
};

const Pack& pack() {
  static const Pack p = [] {
    scene::CellConfig c;
    c.split_radius = 6.0;
    c.outer_radius = 1.3018 * 6.0;
    c.fill_height = 4.0;
    c.settle_ke_threshold = 1e-4;
    Simulation sim = scene::build_cell(c);
    sim.start_drive(c.omega);
    sim.run(2000);
    return Pack{sim.particles(), scene::simulation_params(c)};
  }();
  return p;
}

void compose(benchmark::State& state, contact::ContactParams contact, bool walls, bool gravity) {
  SimulationParams sp = pack().params;
  sp.contact = contact;
  if (!walls) sp.walls = {};
  if (!gravity) sp.gravity = {};
  Simulation sim(pack().particles, sp);  // builds the list once; compute() below reuses it
  ParticleStore p = sim.particles();
  NeighborList nl(sp.skin, sim.forces().has_history());
  nl.build(p);
  if (nl.with_history()) p.enable_wall_history(walls::WallSet::slots);
  ContactStats stats;
  // Positions are frozen, so tangential histories grow each call until every contact sits on the
  // Coulomb cap: reach that steady state first, or early iterations would time a different branch mix.
  for (int k = 0; k < 3000; ++k) sim.forces().compute(p, nl, sp.dt, stats);
  for (auto _ : state) {
    stats.reset();
    sim.forces().compute(p, nl, sp.dt, stats);
    benchmark::DoNotOptimize(p.f.data());
  }
  state.counters["grains"] = static_cast<double>(p.size());
  state.counters["pairs"] = static_cast<double>(nl.size());
  state.counters["grain_evals_per_s"] =
      benchmark::Counter(static_cast<double>(p.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(sim.forces().describe());
}

contact::ContactParams paper() { return {}; }
contact::ContactParams frictionless() {
  auto c = paper();
  c.mu = c.mu_wall = 0.0;
  return c;
}
contact::ContactParams undamped_frictionless() {
  auto c = frictionless();
  c.gamma_n = 0.0;
  return c;
}
contact::ContactParams tangential_damping() {
  auto c = paper();
  c.gamma_t = 10.0;
  return c;
}
contact::ContactParams hooke() {
  auto c = paper();
  c.normal_law = "hooke";
  return c;
}

void BM_paper(benchmark::State& s) { compose(s, paper(), true, true); }
void BM_paper_plus_tangential_damping(benchmark::State& s) { compose(s, tangential_damping(), true, true); }
void BM_hooke(benchmark::State& s) { compose(s, hooke(), true, true); }
void BM_frictionless(benchmark::State& s) { compose(s, frictionless(), true, true); }
void BM_frictionless_undamped(benchmark::State& s) { compose(s, undamped_frictionless(), true, true); }
void BM_frictionless_undamped_no_walls_no_gravity(benchmark::State& s) { compose(s, undamped_frictionless(), false, false); }

BENCHMARK(BM_paper);
BENCHMARK(BM_paper_plus_tangential_damping);
BENCHMARK(BM_hooke);
BENCHMARK(BM_frictionless);
BENCHMARK(BM_frictionless_undamped);
BENCHMARK(BM_frictionless_undamped_no_walls_no_gravity);

}  // namespace

BENCHMARK_MAIN();
