// A study: the cell spec with its layers (the sweep, a preset, --set overrides) expanded into one run per
// fill height of the sweep and realisation (study.realisations, each from its own pack and seed), and the
// figures that pick from those runs. Each run is named by its run id,
// so figures needing the same physics share one run, and a run whose physics did not change keeps its id.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "spec/cell_spec.hpp"
#include "spec/figure_spec.hpp"

namespace dem::spec {

struct StudyInputs {
  std::string cell_spec;                  // e.g. experiments/cell.toml
  std::vector<std::string> layers;        // merged over it in order: experiments/sweep.toml, a preset
  std::vector<std::string> overrides;     // --set key=value, last
  std::vector<std::string> figure_specs;  // experiments/fig1.toml ...
  FigureSettingTable figure_settings;     // what each figure's drawing code reads (figures/pipeline/registry.hpp)
};

struct StudyRun {
  double fill_height = 0.0;       // d
  std::string fill_height_set;    // the override that makes this run: "geometry.fill_height=<exact value>"
  int realisation = 0;            // 0 .. study.realisations - 1
  std::uint64_t seed = 0;         // run.seed of this realisation (realisation_seed)
  std::string seed_set;           // its override: "run.seed=<seed>"
  std::string run_id, pack_id;
  bool uses_pack = false;         // initial.source = "pack"
  scene::CellConfig config;       // the run's resolved cell
};

struct StudyFigure {
  FigureSpec spec;
  FigurePick pick;  // indices into the sweep's heights (Study::runs_at gives their runs)
};

struct Study {
  ResolvedSpec base;                // the layers resolved without a per-run fill height
  std::vector<StudyRun> runs;       // in the sweep's order, the realisations of each height together
  int realisations = 1;
  std::vector<StudyFigure> figures;

  // The runs (indices into `runs`) of the sweep's height i: its realisations, in order.
  std::vector<std::size_t> runs_at(std::size_t height) const {
    std::vector<std::size_t> out;
    for (int k = 0; k < realisations; ++k) out.push_back(height * static_cast<std::size_t>(realisations) + static_cast<std::size_t>(k));
    return out;
  }
};

// The seed of realisation k of a study seeded with `seed`: the seed itself for k = 0 (so a one-realisation
// study keeps its runs), otherwise 48 bits of splitmix64 (Steele, Lea & Flood 2014) of the pair, so
// realisations of studies with neighbouring seeds do not coincide.
std::uint64_t realisation_seed(std::uint64_t seed, int k);

// Throws SpecError (file:line:col) for any bad spec; every run's spec is resolved (and so validated) here.
Study plan_study(const StudyInputs& inputs);

}  // namespace dem::spec
