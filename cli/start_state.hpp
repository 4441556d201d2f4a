// Where a run's grains come from (spec [initial]): the shared settled pack (built on first use and kept
// in a cache directory keyed by its id), an earlier run's final state, or a LAMMPS data file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/cell_run.hpp"
#include "spec/cell_spec.hpp"

namespace dem::app {

// <dir>/<pack id>.h5
std::filesystem::path pack_file(const std::filesystem::path& dir, const spec::ResolvedSpec& spec);

// Settles the shared pack of `spec` (the cell at initial.pack_height) and writes it atomically to `path`.
// With a domain the pack is settled by all its processes and written by the first.
void make_pack(const spec::ResolvedSpec& spec, const std::filesystem::path& path, const scene::ProgressFn& progress,
               Domain* domain = nullptr);

struct RunStart {
  std::optional<scene::CellStart> start;  // empty: insert and settle (initial.source = "settle")
  std::string description;                // for the run file and the log
};

// The start of a run of `spec`; for "pack" the pack is read from (or first made in) `packs_dir`.
RunStart load_start(const spec::ResolvedSpec& spec, const std::filesystem::path& packs_dir,
                    const scene::ProgressFn& progress, Domain* domain = nullptr);

}  // namespace dem::app
