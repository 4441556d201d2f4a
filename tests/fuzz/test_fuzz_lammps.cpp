// Fuzzed LAMMPS data files (issue 15, item 4). Seeds: a small cell's grains written by the project's own
// writer (write_lammps_data), and the hand-written files of tests/unit/test_lammps_data.cpp (comments,
// CRLF, image flags, skipped sections, the "frozen" family split at R_s). Every case is refused with an
// InputError located "FILE:LINE:", or accepted and valid: a consistent store (sizes, frozen grains first,
// finite positions and velocities, finite positive radii and masses, finite inverse masses) from which a
// Simulation of the cell is built and stepped a few steps, ending normally or with a clean StabilityError.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/fuzz_cases.hpp"
#include "fuzz/mutator.hpp"
#include "io/lammps_data.hpp"
#include "scene/cell_run.hpp"

namespace dem::fuzz {
namespace {

scene::CellConfig small_cell() {
  scene::CellConfig c;
  c.split_radius = 4.0;
  c.outer_radius = 1.3018 * 4.0;
  c.dt = 5.0e-4;
  return c;
}

// A small cell's grains: a frozen bottom (rotating inside R_s, static outside) and two mobile layers.
ParticleStore small_pack(const scene::CellConfig& c) {
  ParticleStore p;
  std::uint32_t id = 0;
  for (int frozen = 1; frozen >= 0; --frozen)
    for (int layer = 0; layer < (frozen ? 1 : 2); ++layer)
      for (double x = -4.5; x <= 4.5; x += 1.05)
        for (double y = -4.5; y <= 4.5; y += 1.05) {
          const double r = std::hypot(x, y);
          if (r > c.outer_radius - 0.6) continue;
          const Family fam = !frozen ? Family::mobile : r < c.split_radius ? Family::frozen_rotating : Family::frozen_static;
          const double z = frozen ? -0.5 : 0.6 + 1.1 * layer;
          p.add({x, y, z}, fam == Family::mobile ? Vec3{0.01 * x, -0.01 * y, 0.0} : Vec3{}, fam == Family::mobile ? 1.0 : 0.95,
                fam, id++);
          if (!frozen) p.w.back() = {0.0, 0.0, 0.1};
        }
  return p;
}

const std::vector<std::string> kLammpsLines = {
    "Atoms # sphere", "Atoms # atomic", "Atoms", "Velocities", "Masses", "Pair Coeffs # granular", "Bonds", "Bogus",
    "3 atoms", "0 atoms", "-1 atoms", "2 atom types", "1000000 atom types", "1 0 0 avec", "0 0 0 xy xz yz",
    "-5 5 xlo xhi", "1 1 1.0 1.9098593171027443 0 0 1", "1 0 0 0 0 0 0", "9999 1 1 2 0 0 0", "",
    "# a comment", "\r", "1 1 1 1 1 1 1 1 1 1 1"};

// The store is what the reader promises (lammps_data.hpp and particle_store.hpp); "" or what is wrong.
std::string store_problem(const ParticleStore& p) {
  const std::size_t n = p.size();
  for (std::size_t sz : {p.v.size(), p.w.size(), p.f.size(), p.t.size(), p.x_ref.size(), p.radius.size(), p.mass.size(),
                         p.inv_mass.size(), p.inv_inertia.size(), p.id.size(), p.family.size()})
    if (sz != n) return "columns of different lengths";
  if (p.n_frozen > n) return "n_frozen > size";
  std::set<std::uint32_t> ids;
  for (std::size_t i = 0; i < n; ++i) {
    if (is_frozen(p.family[i]) != (i < p.n_frozen)) return "frozen grains are not first";
    if (!is_finite(p.x[i]) || !is_finite(p.v[i]) || !is_finite(p.w[i])) return "a non-finite position or velocity";
    if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0.0)) return "a radius not finite and > 0";
    if (!(std::isfinite(p.mass[i]) && p.mass[i] > 0.0)) return "a mass not finite and > 0";
    if (is_frozen(p.family[i]) ? (p.inv_mass[i] != 0.0 || p.inv_inertia[i] != 0.0)
                               : !(std::isfinite(p.inv_mass[i]) && p.inv_mass[i] > 0.0 && std::isfinite(p.inv_inertia[i]) &&
                                   p.inv_inertia[i] > 0.0))
      return "an inverse mass or inertia not finite and > 0 (0 for frozen grains)";
    if (!ids.insert(p.id[i]).second) return "duplicate ids";
  }
  return "";
}

// Inputs the fuzzer found accepted, fixed at the reader: a diameter or density whose mass (or moment of
// inertia, or their inverses) overflows or underflows.
TEST(FuzzLammpsData, Regressions) {
  ScratchDir scratch("lammps_regressions");
  io::LammpsTypeMap types;
  types.families = {{1, "mobile"}, {2, "frozen"}};
  types.split_radius = 1.0;
  const fs::path file = scratch.path() / "case.data";
  for (const std::string atom : {"1 1 1.7976931348623157e308 2.0 0 0 0",  // mass inf
                                 "1 1 1e300 2.0 0 0 0",                    // mass inf
                                 "1 1 1.0 1e-320 0 0 0",                   // mass denormal: 1 / mass inf
                                 "1 2 1e-320 2.0 0 0 0"}) {                // mass 0 (a frozen grain too)
    SCOPED_TRACE(atom);
    spit(file, "title\n\n1 atoms\n2 atom types\n\nAtoms # sphere\n\n" + atom + "\n");
    try {
      (void)io::read_lammps_data(file, types);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":8: diameter ", 0), 0u) << e.what();
    }
  }
}

TEST(FuzzLammpsData, MutatedDataFilesAreRefusedLocatedOrValid) {
  ScratchDir scratch("lammps");
  const scene::CellConfig cell = small_cell();
  io::write_lammps_data(scratch.path() / "pack.data", small_pack(cell), "shear3d fuzz seed");
  io::LammpsTypeMap frozen_split;
  frozen_split.families = {{1, "mobile"}, {2, "frozen"}};
  frozen_split.split_radius = cell.split_radius;
  struct SeedFile {
    std::string text;
    io::LammpsTypeMap types;
  };
  const std::vector<SeedFile> seeds = {
      {slurp(scratch.path() / "pack.data"), io::default_lammps_types(cell.split_radius)},
      {"grains for shear3d: 5 atoms (the title line is never read)\n\n"
       "3 atoms        # two bottom grains and one free grain\n2 atom types\n-10.0 10.0 xlo xhi\n-10 10 ylo yhi\n"
       "-1.0 5.0 zlo zhi\n0.0 0.0 0.0 xy xz yz\n\nPair Coeffs # not ours: skipped\n\n1 1.0 1.0\n2 1.0 1.0\n\n"
       "Atoms # sphere\n\n3 1 1.0 1.9098593171027443 0.5 0.25 2.0 0 0 0   # free grain, image flags\n"
       "1 2 1.2 2.0 3.0 4.0 -0.5     # r = 5 > R_s: static\n\t2   2 0.8 2.5 1.0 -1.0 -0.5\t# r = sqrt(2) < R_s: rotating\r\n"
       "\nVelocities\n\n1 0 0 0 0 0 0.5\n3 0.1 -0.2 0.3 1 2 3\n2 0 0 0 0 0 0.25\n",
       frozen_split},
      {"title\n\n2 atoms\n3 atom types\n\nAtoms # sphere\n\n1 1 1.0 2.0 0 0 0\n2 2 1.0 2.0 0 0 2\n\nVelocities\n\n"
       "1 0 0 0 0 0 0\n2 0 0 0 0 0 0\n",
       frozen_split},
  };
  const SimulationParams params = scene::simulation_params(cell);
  for (const auto& s : seeds) {  // the seeds are valid
    spit(scratch.path() / "seed.data", s.text);
    const ParticleStore p = io::read_lammps_data(scratch.path() / "seed.data", s.types);
    ASSERT_EQ(store_problem(p), "");
  }

  Mutator m(kSeed + 7, kLammpsLines);
  Tally tally("LAMMPS data files (written by write_lammps_data, and hand-written)");
  const int n = case_count(4000);
  const fs::path file = scratch.path() / "case.data";
  for (int i = 0; i < n; ++i) {
    const SeedFile& seed = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const std::string text = m.text(seed.text);
    const std::string mutation = "case " + std::to_string(i) + ", seed " + std::to_string(i % seeds.size()) + ": " + m.describe();
    spit(file, text);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const ParticleStore p = io::read_lammps_data(file, seed.types);
      if (const std::string problem = store_problem(p); !problem.empty()) {
        tally.bug("accepted, but the store has " + problem, mutation, text);
        continue;
      }
      try {
        Simulation sim(p, params);
        sim.run(5);
      } catch (const StabilityError&) {  // a clean diagnosis of grains that cannot run
      }
      tally.accepted();
    } catch (const InputError& e) {
      if (located_line(e.what(), file.string(), line_count(text))) tally.refused();
      else tally.bug(std::string("refused without a location: ") + e.what(), mutation, text);
    } catch (const std::exception& e) {
      tally.bug(std::string("threw something other than an InputError or StabilityError: ") + e.what(), mutation, text);
    } catch (...) {
      tally.bug("threw a non-std exception", mutation, text);
    }
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(5)) tally.bug("took over 5 s", mutation, text);
  }
  EXPECT_EQ(tally.bugs(), 0);
}

}  // namespace
}  // namespace dem::fuzz
