// The time series of a driven cell (measure/observables.hpp): each observable against a closed form on
// hand-placed grains, the contact count against the force loop's own, the torque's mean against the
// averaged field's, and recording that changes no bit of the run.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "measure/observables.hpp"
#include "scene/cell_run.hpp"
#include "sim/energy_budget.hpp"
#include "support/same_bits.hpp"

namespace dem {
namespace {

using test::same_bits;

measure::ObservableGeometry geometry() {
  measure::ObservableGeometry g;
  g.surface_height = 3.0;
  g.surface_depth = 1.0;  // the layer: h > 2
  g.axis_radius = 1.0;
  g.surface_radii = {2.0, 4.0};
  g.surface_window = 0.5;
  return g;
}

double column(const std::vector<double>& sample, const std::string& name, std::size_t k = 0) {
  std::size_t at = 0;
  for (const auto& c : measure::observable_columns(geometry(), false)) {
    if (c.name == name) return sample.at(at + k);
    at += c.width;
  }
  ADD_FAILURE() << "no observable " << name;
  return NAN;
}

TEST(Observables, EachValueMatchesItsClosedForm) {
  ParticleStore p;
  // A frozen disk grain under the first mobile one, overlapping it by 0.02 d; a force and torque on it.
  p.add({0.3, 0.0, 0.5}, {}, 1.0, Family::frozen_rotating, 0);
  // Mobile: two touching grains (overlap 0.05 d) in rigid rotation at Omega = 0.2 about z, one on the
  // axis column (r = 0.3 < 1) and one at r = 2 in the surface layer; a third alone at r = 4.
  const double omega = 0.2;
  auto spin = [&](Vec3 x) { return Vec3{-omega * x.y, omega * x.x, 0.0}; };
  p.add({0.3, 0.0, 1.48}, spin({0.3, 0.0, 1.48}), 1.0, Family::mobile, 1);
  p.add({0.0, 2.0, 2.5}, spin({0.0, 2.0, 2.5}), 1.0, Family::mobile, 2);
  p.add({0.0, 2.95, 2.5}, spin({0.0, 2.95, 2.5}), 1.0, Family::mobile, 3);
  p.add({4.0, 0.0, 2.5}, spin({4.0, 0.0, 2.5}), 1.0, Family::mobile, 4);
  p.w[4] = {0.0, 0.0, 3.0};
  p.f[0] = {1.0, 2.0, 5.0};
  p.t[0] = {0.0, 0.0, 0.25};
  const std::vector<double> s = measure::sample_observables(p, geometry(), nullptr);
  // Grains of d = 1 have m = 1 and I = m d^2 / 10.
  double ke = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) ke += 0.5 * norm2(p.v[i]);
  EXPECT_DOUBLE_EQ(column(s, "ke_translational"), ke);
  EXPECT_DOUBLE_EQ(column(s, "ke_rotational"), 0.5 * 0.1 * 9.0);
  // Contacts: frozen 0 - mobile 1 (overlap 0.02), mobile 2 - mobile 3 (overlap 0.05).
  EXPECT_EQ(column(s, "contacts"), 2.0);
  EXPECT_NEAR(column(s, "overlap_mean"), 0.035, 1e-12);
  EXPECT_NEAR(column(s, "overlap_max"), 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(column(s, "coordination"), (2.0 * 1 + 1) / 4.0);
  // (x F)_z + T_z of the disk grain: 0.3 * 2 - 0 * 1 + 0.25.
  EXPECT_DOUBLE_EQ(column(s, "drive_torque"), 0.3 * 2.0 + 0.25);
  // Grain 1 sits at h = 1.48, below the surface layer: omega_0 has no grain.
  EXPECT_TRUE(std::isnan(column(s, "omega_0")));
  EXPECT_EQ(column(s, "omega_0_moment"), 0.0);
  // Rigid rotation: the ring at r = 2 (grains 2 at r = 2, 3 at r = 2.95 is outside +-0.5) gives Omega; the
  // one at r = 4 too.
  EXPECT_NEAR(column(s, "surface_omega", 0), omega, 1e-15);
  EXPECT_NEAR(column(s, "surface_omega", 1), omega, 1e-15);
  // Raise grain 1 into the layer: omega_0 = Omega, its moment m r^2 = 0.09.
  p.x[1].z = 2.5;
  const std::vector<double> raised = measure::sample_observables(p, geometry(), nullptr);
  EXPECT_NEAR(column(raised, "omega_0"), omega, 1e-15);
  EXPECT_NEAR(column(raised, "omega_0_moment"), 0.09, 1e-15);
  EXPECT_EQ(column(raised, "contacts"), 1.0);  // it left the disk grain
}

scene::CellConfig driven_cell() {
  scene::CellConfig c;
  c.split_radius = 4.0;
  c.outer_radius = 1.3018 * 4.0;
  c.fill_height = 2.5;
  c.omega = 0.1;
  c.transient_time = 0.2;
  c.average_time = 0.5;
  c.sample_interval = 0.01;
  c.blocks = 5;
  return c;
}

TEST(Observables, ContactCountIsTheForceLoopsOwn) {
  // Counted from positions on a cell grid, independently of the Verlet list the forces use.
  const scene::CellConfig c = driven_cell();
  Simulation sim = scene::build_cell(c);
  sim.start_drive(c.omega);
  measure::ObservableGeometry g;
  g.surface_height = c.fill_height;
  for (int k = 0; k < 5; ++k) {
    sim.run(200);
    const std::vector<double> s = measure::sample_observables(sim.particles(), g, nullptr);
    EXPECT_EQ(s[2], static_cast<double>(sim.last_contacts().contacts)) << "after " << sim.step() << " steps";
    EXPECT_GT(s[2], 100.0);
    EXPECT_LE(s[4], sim.last_contacts().max_overlap_ratio + 1e-15);  // the guard's maximum includes walls
  }
}

TEST(Observables, RecordingThemChangesNoBitAndTheTorqueMeanIsTheFields) {
  scene::CellConfig c = driven_cell();
  c.observables_interval = 0.0;
  const scene::CellRunResult without = scene::run_cell(c);
  EXPECT_EQ(without.observables.samples(), 0u);
  c.observables_interval = c.sample_interval;  // every sample the field takes
  const scene::CellRunResult with = scene::run_cell(c);
  EXPECT_TRUE(same_bits(without.final_state.particles.x, with.final_state.particles.x));
  EXPECT_TRUE(same_bits(without.final_state.particles.v, with.final_state.particles.v));
  EXPECT_TRUE(same_bits(without.omega.omega, with.omega.omega));
  const auto& s = with.observables;
  // One sample at every global multiple of the interval after the drive starts, up to the end.
  const long every = std::lround(c.sample_interval / c.dt);
  const long first = std::lround(s.drive_start_time / c.dt), last = std::lround(s.average_end_time / c.dt);
  EXPECT_EQ(s.every, every);
  EXPECT_EQ(static_cast<long>(s.samples()), last / every - first / every);
  EXPECT_EQ(s.step.back(), last);
  // The averaging window's samples are the field's: the same torque mean (to round-off).
  const measure::ObservableColumn* torque = s.find("drive_torque");
  ASSERT_NE(torque, nullptr);
  double sum = 0.0;
  long n = 0;
  for (std::size_t k = 0; k < s.samples(); ++k)
    if (s.time[k] > s.average_start_time + 1e-9) sum += torque->values[k], ++n;
  EXPECT_EQ(n, with.omega.samples);
  EXPECT_NEAR(sum / n, with.omega.drive_torque, 1e-12 * std::fabs(with.omega.drive_torque));
  EXPECT_LT(with.omega.drive_torque, 0.0);  // the grains resist the disk
  EXPECT_NEAR(s.average_end_time - s.average_start_time, c.average_time, 1e-9);
  EXPECT_NEAR(s.average_start_time - s.drive_start_time, c.transient_time, c.sample_interval);
}

TEST(Observables, EnergyBudgetTermsFollowTheBudget) {
  scene::CellConfig c = driven_cell();
  c.energy_budget = true;
  c.observables_interval = c.sample_interval;  // the run ends on a sample
  const scene::CellRunResult r = scene::run_cell(c);
  ASSERT_TRUE(r.energy);
  const measure::ObservableColumn* work = r.observables.find("energy_drive_work");
  const measure::ObservableColumn* residual = r.observables.find("energy_residual");
  ASSERT_NE(work, nullptr);
  ASSERT_NE(residual, nullptr);
  // The last sample is taken at the last step: the budget's final terms.
  EXPECT_EQ(work->values.back(), r.energy->drive_work);
  EXPECT_EQ(residual->values.back(), r.energy->residual());
  EXPECT_EQ(scene::run_cell([&] { auto d = c; d.energy_budget = false; return d; }()).observables.find("energy_drive_work"), nullptr);
}

}  // namespace
}  // namespace dem
