#include "hard/scene_tools.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/observer.hpp"

namespace dem::hard {

std::optional<std::string> stop_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const StabilityError& e) {
    return std::string(e.what());
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

scene::CellConfig small_cell(const Params& params) {
  scene::CellConfig c;
  c.split_radius = params.number("split_radius");
  c.outer_radius = 1.3018 * c.split_radius;
  c.fill_height = params.number("fill_height");
  c.omega = params.number("omega");
  c.seed = static_cast<std::uint64_t>(params.number("seed"));
  return c;
}

PouredGas poured_gas(const scene::InsertionParams& ins, std::uint64_t seed, double dt) {
  PouredGas gas;
  Rng rng(seed);
  scene::insert_grains(gas.grains, ins, rng, 0);
  gas.params.dt = dt;
  gas.params.walls.cylinder = walls::CylinderWall{ins.container_radius};
  gas.params.walls.floor = walls::PlaneWall{0.0};
  return gas;
}

bool all_finite(const ParticleStore& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!is_finite(p.x[i]) || !is_finite(p.v[i]) || !is_finite(p.w[i])) return false;
  return true;
}

namespace {

class Watcher final : public Observer {
 public:
  explicit Watcher(Watch& w) : w_(w) {}
  void observe(const Simulation& sim) override {
    const ParticleStore& p = sim.particles();
    const ContactStats& c = sim.last_contacts();
    if (c.max_overlap_ratio > w_.max_overlap && c.a < p.size()) {
      w_.max_overlap = c.max_overlap_ratio;
      w_.worst_r = std::hypot(p.x[c.a].x, p.x[c.a].y);
      w_.worst_z = p.x[c.a].z;
    }
    for (std::size_t i = p.n_frozen; i < p.size(); ++i) {
      w_.lowest = std::min(w_.lowest, p.x[i].z);
      w_.max_speed = std::max(w_.max_speed, norm(p.v[i]));
      w_.max_radius = std::max(w_.max_radius, std::hypot(p.x[i].x, p.x[i].y));
      if (!is_finite(p.x[i]) || !is_finite(p.v[i]) || !is_finite(p.w[i])) w_.finite = false;
    }
    ++w_.steps;
  }

 private:
  Watch& w_;
};

}  // namespace

Watch run_watched(Simulation& sim, long steps) {
  Watch w;
  Watcher watcher(w);
  sim.add_observer(&watcher, 1);
  w.stop = stop_of([&] { sim.run(steps); });
  sim.clear_observers();
  return w;
}

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : b.empty() ? a : a + "; " + b; }

}  // namespace dem::hard
