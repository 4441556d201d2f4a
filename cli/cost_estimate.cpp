#include "cli/cost_estimate.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/rng.hpp"
#include "scene/bottom_layer.hpp"

namespace dem::app {

CostEstimate estimate_cost(const scene::CellConfig& c) {
  // The bottom as rings (cheap to lay; a random bottom has about as many grains, 1.0 against ~1.02
  // per d^2, and laying it means settling a pack), the mobile grains from the fill volume.
  ParticleStore bottom;
  Rng rng(c.seed);
  scene::add_ring_bottom(bottom, {c.split_radius, c.outer_radius, c.bottom_diameter, -0.5 * c.bottom_diameter}, rng, 0);
  CostEstimate e;
  e.frozen = static_cast<double>(bottom.size());
  const double r_in = c.outer_radius - 0.5 * c.diameter;
  e.mobile = 0.58 * std::numbers::pi * r_in * r_in * c.fill_height / (std::numbers::pi / 6.0 * std::pow(c.diameter, 3));
  e.transient_steps = c.steps(c.transient_time);
  e.average_steps = c.steps(c.average_time);
  e.settle_steps_max = c.steps(c.settle_max_time);
  e.driven_particle_steps = (e.frozen + e.mobile) * static_cast<double>(e.transient_steps + e.average_steps);
  return e;
}

std::string speed_file_path(const std::string& argv0) {
  std::error_code ec;
  const auto exe = std::filesystem::weakly_canonical(std::filesystem::path(argv0), ec);
  return (exe.parent_path().parent_path() / "measured-speed.json").string();
}

std::optional<MeasuredSpeed> measured_speed(const std::string& argv0) {
  const std::string path = speed_file_path(argv0);
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    MeasuredSpeed s;
    s.particle_steps_per_s = j.at("particle_steps_per_s").get<double>();
    s.source = path + " (" + std::to_string(j.at("particles").get<long>()) + " grains, median of " +
               std::to_string(j.at("repeats").get<int>()) + ", revision " + j.value("code_revision", "?") + ")";
    if (!(s.particle_steps_per_s > 0.0)) return std::nullopt;
    return s;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

}  // namespace dem::app
