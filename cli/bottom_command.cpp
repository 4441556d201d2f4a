// `shear3d bottom SPEC`: the rough bottom the spec's runs stand on (geometry.bottom, its seed), measured
// as layer_roughness does: grains per d^2, the largest and mean clearance (how far a point of the layer
// lies from the nearest bottom centre: a grain of diameter d sinks to within sqrt(d^2 - c^2) of the
// mid-plane), the spread of the centre heights. For "random" also the floor layer of the settled pack
// it came from, before its holes were filled, and that pack's lowest d (the floor layer with the grains
// nested in its holes). One JSON line.
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "scene/cell_bottom.hpp"
#include "spec/cell_spec.hpp"

namespace dem::app {

namespace {

nlohmann::json roughness_json(const scene::LayerRoughness& r) {
  return {{"grains", r.grains},
          {"per_d2", r.per_area},
          {"largest_clearance", r.largest_clearance},
          {"mean_clearance", r.mean_clearance},
          {"height_spread", r.height_spread}};
}

}  // namespace

int bottom_command(const SpecArgs& a) {
  const spec::ResolvedSpec spec = spec::load_cell_spec(a.spec, a.overrides, a.presets);
  const scene::CellConfig& c = spec.config;
  ParticleStore p;
  Rng rng(c.seed);  // as build_cell: the bottom is the first thing a pack draws
  scene::RandomBottomReport report;
  scene::add_cell_bottom(p, c, rng, &report);
  std::vector<Vec3> centres(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.size()));
  const double r_layer = c.outer_radius - 0.5 * c.bottom_diameter;
  nlohmann::json j{{"bottom", c.bottom},
                   {"split_radius", c.split_radius},
                   {"seed", c.seed},
                   {"layer", roughness_json(scene::layer_roughness(centres, r_layer))}};
  if (c.bottom == "random") {
    j["source_floor_layer"] = roughness_json(report.source);
    j["source_lowest_d"] = roughness_json(report.source_lowest);
    j["filled"] = report.filled;
    j["source_settle_time"] = report.settle_time;
  }
  fmt::print("{}\n", j.dump());
  return static_cast<int>(ExitCode::ok);
}

}  // namespace dem::app
