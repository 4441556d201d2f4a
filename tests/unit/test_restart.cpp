// Capturing and restoring a simulation's state continues the run bit for bit: the basis of
// checkpoint/resume. Checked on a driven cell with frequent rebuilds and re-sorts in the window.
#include <gtest/gtest.h>

#include <unistd.h>


#include <cmath>
#include <filesystem>

#include "io/checkpoint.hpp"
#include "scene/cell_run.hpp"

#include "support/same_bits.hpp"
#include "support/same_store.hpp"

namespace dem {
namespace {

using test::same_bits;

// Every field of two results, bit for bit.
void expect_same_result(const measure::OmegaResult& a, const measure::OmegaResult& b) {
  EXPECT_TRUE(same_bits(a.omega, b.omega));
  EXPECT_TRUE(same_bits(a.omega_err, b.omega_err));
  EXPECT_TRUE(same_bits(a.omega_err_fixed, b.omega_err_fixed));
  EXPECT_TRUE(same_bits(a.omega_tau_int, b.omega_tau_int));
  EXPECT_TRUE(same_bits(a.omega_plateau, b.omega_plateau));
  EXPECT_TRUE(same_bits(a.count, b.count));
  EXPECT_TRUE(same_bits(a.packing_fraction, b.packing_fraction));
  EXPECT_TRUE(same_bits(a.surface_omega, b.surface_omega));
  EXPECT_TRUE(same_bits(a.surface_err, b.surface_err));
  EXPECT_TRUE(same_bits(a.surface_err_fixed, b.surface_err_fixed));
  EXPECT_TRUE(same_bits(a.surface_tau_int, b.surface_tau_int));
  EXPECT_TRUE(same_bits(a.axial_omega, b.axial_omega));
  EXPECT_TRUE(same_bits(a.axial_err, b.axial_err));
  EXPECT_TRUE(same_bits(a.axial_tau_int, b.axial_tau_int));
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_TRUE(same_bits(std::vector<double>{a.drive_torque, a.drive_torque_err, a.drive_torque_err_fixed, a.drive_torque_tau_int},
                        std::vector<double>{b.drive_torque, b.drive_torque_err, b.drive_torque_err_fixed, b.drive_torque_tau_int}));
}

scene::CellConfig small_driven_cell() {
  scene::CellConfig c;
  c.split_radius = 4.0;
  c.outer_radius = 1.3018 * 4.0;
  c.fill_height = 2.5;
  c.skin = 0.05;               // rebuild often...
  c.sort_every_rebuilds = 2;   // ...and re-sort at every other rebuild
  c.omega = 0.1;               // turn fast enough to move the disk grains past the skin
  return c;
}

TEST(Restart, RestoredStateContinuesBitForBit) {
  const scene::CellConfig c = small_driven_cell();
  Simulation original = scene::build_cell(c);
  original.start_drive(c.omega);
  original.run(3000);
  const SimulationState saved = original.capture();
  const long builds_at_capture = original.neighbor_builds();

  original.run(4000);
  Simulation restored(saved, scene::simulation_params(c));
  restored.run(4000);

  EXPECT_GT(original.neighbor_builds() - builds_at_capture, 5);  // the window saw rebuilds and sorts
  EXPECT_EQ(restored.step(), original.step());
  EXPECT_EQ(restored.neighbor_builds(), original.neighbor_builds());
  test::expect_same_store(original.particles(), restored.particles());
  EXPECT_TRUE(same_bits(original.capture().neighbors.shear, restored.capture().neighbors.shear));
}

TEST(Restart, RestartingFromParticlesAloneIsNotBitwise) {
  // What the full state buys: a new Simulation from the particles alone forgets the pair histories
  // and the list schedule, and the trajectories part at once.
  const scene::CellConfig c = small_driven_cell();
  Simulation original = scene::build_cell(c);
  original.start_drive(c.omega);
  original.run(3000);
  Simulation from_particles(original.particles(), scene::simulation_params(c));
  from_particles.start_drive(c.omega);
  original.run(1000);
  from_particles.run(1000);
  EXPECT_FALSE(same_bits(original.particles().x, from_particles.particles().x));
}

TEST(Restart, RelistingInPlaceIsResettingToACopy) {
  // relist_particles() (a start from a file made elsewhere: this run's skin) does what
  // reset_particles(copy of the grains) did, without the copy: the same lists, histories and bits.
  const scene::CellConfig c = small_driven_cell();
  Simulation a = scene::build_cell(c);
  a.start_drive(c.omega);
  a.run(3000);
  SimulationParams wider = scene::simulation_params(c);
  wider.skin = 0.3;
  Simulation in_place(a.capture(), wider), from_copy(a.capture(), wider);
  in_place.relist_particles();
  from_copy.reset_particles(ParticleStore(from_copy.particles()));
  EXPECT_EQ(in_place.neighbors().size(), from_copy.neighbors().size());
  EXPECT_GT(in_place.neighbors().size(), a.neighbors().size());  // the wider skin took effect
  in_place.run(2000);
  from_copy.run(2000);
  test::expect_same_store(in_place.particles(), from_copy.particles());
  EXPECT_TRUE(same_bits(in_place.capture().neighbors.shear, from_copy.capture().neighbors.shear));
}

TEST(Restart, InconsistentStateIsRejected) {
  const scene::CellConfig c = small_driven_cell();
  Simulation sim = scene::build_cell(c);
  SimulationState s = sim.capture();
  s.neighbors.shear.pop_back();
  EXPECT_THROW(Simulation(s, scene::simulation_params(c)), std::invalid_argument);
  s = sim.capture();
  s.neighbors.second.back() = static_cast<std::uint32_t>(s.particles.size());
  EXPECT_THROW(Simulation(s, scene::simulation_params(c)), std::invalid_argument);
}

TEST(Restart, CheckpointFileRoundTripResumesBitForBit) {
  // The same continuation, through an HDF5 checkpoint on disk.
  const scene::CellConfig c = small_driven_cell();
  Simulation original = scene::build_cell(c);
  original.start_drive(c.omega);
  original.run(2000);
  const auto dir = std::filesystem::temp_directory_path() / ("shear3d_ckpt_" + std::to_string(::getpid()));
  const auto file = dir / "checkpoint.h5";
  io::write_checkpoint(file, original.capture(), "test");
  original.run(3000);
  std::string label;
  Simulation resumed(io::read_checkpoint(file, &label), scene::simulation_params(c));
  resumed.run(3000);
  EXPECT_EQ(label, "test");
  EXPECT_EQ(resumed.step(), original.step());
  EXPECT_TRUE(same_bits(original.particles().x, resumed.particles().x));
  EXPECT_TRUE(same_bits(original.particles().v, resumed.particles().v));
  EXPECT_TRUE(same_bits(original.particles().w, resumed.particles().w));
  EXPECT_TRUE(same_bits(original.capture().neighbors.shear, resumed.capture().neighbors.shear));
  std::filesystem::remove_all(dir);
}

TEST(Restart, FrictionlessCheckpointHasNoHistoryAndStillResumes) {
  scene::CellConfig c = small_driven_cell();
  c.contact.mu = c.contact.mu_wall = 0.0;
  Simulation original = scene::build_cell(c);
  original.start_drive(c.omega);
  const auto dir = std::filesystem::temp_directory_path() / ("shear3d_ckpt0_" + std::to_string(::getpid()));
  io::write_checkpoint(dir / "c.h5", original.capture());
  Simulation resumed(io::read_checkpoint(dir / "c.h5"), scene::simulation_params(c));
  EXPECT_TRUE(resumed.capture().neighbors.shear.empty());
  EXPECT_TRUE(resumed.particles().wall_shear.empty());
  original.run(1000);
  resumed.run(1000);
  EXPECT_TRUE(same_bits(original.particles().x, resumed.particles().x));
  std::filesystem::remove_all(dir);
}

TEST(Restart, ResumedCellRunGivesTheUninterruptedFieldsBitForBit) {
  // A cell run hands out checkpoints in its transient and averaging stages; runs resumed from one of
  // each must end with exactly the uninterrupted result (and checkpointing must not perturb the run).
  scene::CellConfig c = small_driven_cell();
  c.transient_time = 0.3;
  c.average_time = 0.6;
  c.sample_interval = 0.01;
  c.blocks = 3;
  c.observables_interval = 0.02;  // the time series too must come out whole
  const scene::CellRunResult plain = scene::run_cell(c);
  auto expect_same_series = [&](const scene::CellRunResult& r) {
    ASSERT_EQ(r.observables.step, plain.observables.step);
    EXPECT_TRUE(same_bits(r.observables.time, plain.observables.time));
    ASSERT_EQ(r.observables.columns.size(), plain.observables.columns.size());
    for (std::size_t k = 0; k < r.observables.columns.size(); ++k)
      EXPECT_TRUE(same_bits(r.observables.columns[k].values, plain.observables.columns[k].values)) << r.observables.columns[k].name;
  };
  EXPECT_GE(plain.observables.samples(), 40u);
  std::vector<scene::CellCheckpoint> saved;
  scene::CheckpointHooks hooks;
  hooks.every_steps = 1000;
  hooks.save = [&](const scene::CellCheckpoint& k) { saved.push_back(k); };
  const scene::CellRunResult with_checkpoints = scene::run_cell(c, {}, {}, hooks);
  EXPECT_TRUE(same_bits(plain.omega.omega, with_checkpoints.omega.omega));
  const scene::CellCheckpoint* in_transient = nullptr;
  const scene::CellCheckpoint* in_average = nullptr;
  for (const auto& k : saved) {
    if (k.stage == "transient" && !in_transient) in_transient = &k;
    if (k.stage == "average" && k.sim.step < k.average_end_step - 1000) in_average = &k;  // mid-average
  }
  ASSERT_NE(in_transient, nullptr);
  ASSERT_NE(in_average, nullptr);
  for (const scene::CellCheckpoint* k : {in_transient, in_average}) {
    scene::CheckpointHooks resume;
    resume.resume = k;
    const scene::CellRunResult r = scene::run_cell(c, {}, {}, resume);
    SCOPED_TRACE(k->stage);
    EXPECT_EQ(r.resumed_from_step, k->sim.step);
    EXPECT_TRUE(same_bits(plain.omega.omega, r.omega.omega));
    expect_same_result(plain.omega, r.omega);
    expect_same_series(r);
  }
  // The averaging accumulators also survive the checkpoint file (every double, the blocking tree included).
  const auto dir = std::filesystem::temp_directory_path() / ("shear3d_ckpt_avg_" + std::to_string(::getpid()));
  io::write_cell_checkpoint(dir / "checkpoint.h5", *in_average, "avg");
  const scene::CellCheckpoint from_file = io::read_cell_checkpoint(dir / "checkpoint.h5");
  std::filesystem::remove_all(dir);
  scene::CheckpointHooks resume;
  resume.resume = &from_file;
  const scene::CellRunResult r = scene::run_cell(c, {}, {}, resume);
  SCOPED_TRACE("average, through the checkpoint file");
  expect_same_result(plain.omega, r.omega);
  expect_same_series(r);
  // The run is long enough for the blocking to see several levels.
  EXPECT_GE(plain.omega.samples, 32);
  EXPECT_TRUE(std::isfinite(plain.omega.drive_torque_tau_int));
}

}  // namespace
}  // namespace dem
