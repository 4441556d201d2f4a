#include "spec/study.hpp"

#include <charconv>

namespace dem::spec {

namespace {
// The shortest decimal text that reads back as exactly `x`.
std::string exact(double x) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  return std::string(buf, end);
}
}  // namespace

std::uint64_t realisation_seed(std::uint64_t seed, int k) {
  if (k == 0) return seed;
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(k);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return (z ^ (z >> 31)) >> 16;
}

Study plan_study(const StudyInputs& in) {
  Study s;
  s.base = load_cell_spec(in.cell_spec, in.overrides, in.layers);
  const auto& sweep = s.base.sweep_heights;
  if (sweep.empty())
    throw SpecError(s.base.source + ":1:1: the study needs [sweep] fill_heights = [...] (see experiments/sweep.toml)");
  for (std::size_t i = 0; i < sweep.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (sweep[i] == sweep[j]) throw SpecError(s.base.source + ":1:1: sweep.fill_heights lists H = " + exact(sweep[i]) + " d twice");
  s.realisations = s.base.realisations;
  for (const double h : sweep)
    for (int k = 0; k < s.realisations; ++k) {
      StudyRun r;
      r.fill_height = h;
      r.fill_height_set = "geometry.fill_height=" + exact(h);
      r.realisation = k;
      r.seed = realisation_seed(s.base.config.seed, k);
      r.seed_set = "run.seed=" + std::to_string(r.seed);
      std::vector<std::string> overrides = in.overrides;
      overrides.push_back(r.fill_height_set);
      if (k > 0) overrides.push_back(r.seed_set);  // realisation 0 is the spec as written
      const ResolvedSpec spec = load_cell_spec(in.cell_spec, overrides, in.layers);
      r.run_id = spec.run_id;
      r.pack_id = spec.pack_id;
      r.uses_pack = spec.initial.source == scene::InitialSource::pack;
      r.config = spec.config;
      s.runs.push_back(r);
    }
  for (const auto& path : in.figure_specs) {
    StudyFigure f;
    f.spec = load_figure_spec(path, s.base.config.split_radius, in.figure_settings);
    f.pick = pick_runs(f.spec, sweep);
    if (f.pick.runs.empty())
      throw SpecError(path + ":1:1: no H of the sweep passes this figure's [runs] filter");
    s.figures.push_back(std::move(f));
  }
  return s;
}

}  // namespace dem::spec
