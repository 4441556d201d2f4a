// Grains exactly on the axis (r = 0) and exactly on the split radius (r = R_s): the omega estimator
// divides by sum m r^2, the bins have edges at r = R_s, the torque has lever arm 0. Columns of grains are
// stacked there on the bottom and the disk driven; the measured field, profiles and torque must be finite
// wherever a bin holds grains.
#include <cmath>

#include "core/rng.hpp"
#include "hard/scenarios.hpp"
#include "hard/scene_tools.hpp"
#include "measure/omega_field.hpp"
#include "scene/cell_bottom.hpp"
#include "scene/cell_run.hpp"

namespace dem::hard {

namespace {

// Bins holding grains whose value is Inf, or NaN where NaN is not allowed (`nan_ok(k)`: the bin's grains
// all sat exactly on the axis, where omega = sum m r v_theta / sum m r^2 is 0/0: reported as no data).
template <class NanOk>
long bad_bins(const std::vector<double>& value, const std::vector<double>& count, NanOk nan_ok, long& undefined) {
  long bad = 0;
  for (std::size_t k = 0; k < value.size() && k < count.size(); ++k) {
    if (!(count[k] > 0.0) || std::isfinite(value[k])) continue;
    if (std::isnan(value[k]) && nan_ok(k)) ++undefined;
    else ++bad;
  }
  return bad;
}

Outcome on_axis(const Params& params, long steps) {
  scene::CellConfig c;
  c.split_radius = params.number("split_radius");
  c.outer_radius = 1.3018 * c.split_radius;
  ParticleStore p;
  Rng rng(1);
  scene::add_cell_bottom(p, c, rng);
  const int height = static_cast<int>(params.number("column"));
  std::uint32_t id = static_cast<std::uint32_t>(p.size());
  for (const Vec3 foot : {Vec3{0, 0, 0}, Vec3{c.split_radius, 0, 0}, Vec3{0, -c.split_radius, 0}})
    for (int k = 0; k < height; ++k) p.add({foot.x, foot.y, 0.55 + 1.02 * k}, {}, 1.0, Family::mobile, id++);
  Simulation sim(std::move(p), scene::simulation_params(c));
  sim.start_drive(params.number("omega"));
  measure::OmegaGrid grid;
  grid.r_max = c.outer_radius;
  grid.h_max = height + 1.0;
  grid.surface_height = height - 0.5;
  const long every = 100, samples = std::max(10L, steps / every);
  measure::OmegaField field(grid, samples / 5, every * sim.params().dt);
  sim.add_observer(&field, every);
  Outcome o;
  o.invariant = "omega(r, h), the surface and axial profiles and the disk torque finite in every bin holding grains, "
                "except bins whose grains all sit exactly on the axis (0/0: no data, never Inf)";
  const auto stop = stop_of([&] { sim.run(samples * every); });
  sim.clear_observers();
  o.steps = sim.step();
  o.stopped = stop.has_value();
  o.diagnosis = stop.value_or("");
  if (o.stopped) return o;
  const measure::OmegaResult r = field.result();
  // In this scene the innermost radial bin and the axial column hold the axis column's grains only.
  const std::size_t nr = r.r_edges.size() - 1;
  long undefined = 0;
  const long bad = bad_bins(r.omega, r.count, [&](std::size_t k) { return k % nr == 0; }, undefined) +
                   bad_bins(r.surface_omega, r.surface_count, [](std::size_t k) { return k == 0; }, undefined) +
                   bad_bins(r.axial_omega, r.axial_count, [](std::size_t) { return true; }, undefined) +
                   (std::isfinite(r.drive_torque) ? 0 : 1);
  o.worst = static_cast<double>(bad);
  o.limit = 0.0;
  double r_min = 1e9;
  for (std::size_t i = sim.particles().n_frozen; i < sim.particles().size(); ++i)
    r_min = std::min(r_min, std::hypot(sim.particles().x[i].x, sim.particles().x[i].y));
  o.measured = {{"bins with Inf, or NaN off the axis", static_cast<double>(bad)},
                {"bins undefined (every grain exactly on the axis: 0/0, no data)", static_cast<double>(undefined)},
                {"disk torque (m g d)", r.drive_torque}, {"smallest r at the end (d)", r_min}};
  o.kept = bad == 0 && all_finite(sim.particles());
  return o;
}

}  // namespace

Scenario grains_on_axis_scenario() {
  return {"grains_on_axis", "columns of grains stacked exactly at r = 0 and at r = R_s on the driven bottom",
          {{"split_radius", false, 4.0, "", "R_s, d"},
           {"column", false, 4, "", "grains in each column"},
           {"omega", false, 0.1, "", "disk angular velocity, sqrt(g/d)"}},
          &on_axis};
}

}  // namespace dem::hard
