// Checkpoint files: a SimulationState on disk, so a run killed at any moment resumes from its last
// checkpoint and continues bit for bit (every double is stored exactly; nothing is recomputed).
//
// Layout (format "shear3d-checkpoint", format_version 1, kind "simulation" or "cell"; [N] grains,
// [P] listed pairs):
//   /            attrs format, format_version, kind, step, drive_omega, drive_start_step, n_frozen,
//                      rebuilds_since_sort, neighbor_builds, code_revision, and a free `label`
//   /particles/{x,v,w,f,t,x_ref} [N][3]; {radius,mass,inv_mass,inv_inertia} [N]; {id,family} [N] int64
//   /particles/wall_shear_<k> [N][3] for each wall-history slot (attr wall_slots)
//   /neighbors/{first,second} [P] int64; shear [P][3] (with friction); x_at_build [N][3]
//   /energy      attrs of the energy budget (sim/energy_budget.hpp), if the run keeps one
// Empty arrays are not written; their absence reads back as empty. Written atomically.
#pragma once

#include <filesystem>
#include <string>

#include "scene/cell_run.hpp"
#include "sim/simulation.hpp"

namespace dem::io {

void write_checkpoint(const std::filesystem::path& path, const SimulationState& state, const std::string& label = "");
SimulationState read_checkpoint(const std::filesystem::path& path, std::string* label = nullptr);

// A cell run in its driven stages: the simulation state above plus /protocol (stage, stage end steps,
// packing and settle reports as attributes) and /field (the averaging accumulators, exactly): attrs
// samples, accumulators (2: fixed blocks + blocking tree); per accumulator <field|surface|axial|torque>
// the fixed blocks {num,den,num_total,den_total,sum_q,sum_q2,n_q} (attr blocks) and the blocking tree in
// <acc>/blocking (attr samples; shift, shift_set [bins]; pending_num, pending_den, sum_d, sum_y, sum_yy,
// sum_yd, sum_dd [levels x bins]). An "average" checkpoint without `accumulators` (an older shear3d) is
// refused with an error, which a run treats as an unreadable checkpoint: it starts afresh.
void write_cell_checkpoint(const std::filesystem::path& path, const scene::CellCheckpoint& checkpoint,
                           const std::string& label = "");
scene::CellCheckpoint read_cell_checkpoint(const std::filesystem::path& path, std::string* label = nullptr);

}  // namespace dem::io
