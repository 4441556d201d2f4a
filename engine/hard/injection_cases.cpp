// NaN injected into one grain's position, velocity or spin in the middle of a driven run that
// checkpoints to disk: the run must stop at the first step that sees it, the last checkpoint must be
// untouched on disk and resume the run bit for bit (up to the injection, against a run never injected).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "hard/scenarios.hpp"
#include "hard/scene_tools.hpp"
#include "io/checkpoint.hpp"
#include "scene/cell_run.hpp"
#include <cstring>
#include <vector>

namespace dem::hard {

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Outcome inject(const Params& params, long steps) {
  scene::CellConfig c;
  c.split_radius = params.number("split_radius");
  c.outer_radius = 1.3018 * c.split_radius;
  c.fill_height = 0.6 * c.split_radius;
  Simulation sim = scene::build_cell(c);
  sim.start_drive(c.omega);
  Simulation reference(sim.capture(), sim.params());
  const long every = std::max(1L, steps / 5), inject_at = sim.step() + steps / 2 + every / 3;
  const std::string field = params.word("field");
  char pattern[] = "/tmp/shear3d-hard-XXXXXX";
  const std::filesystem::path dir = mkdtemp(pattern);
  const std::filesystem::path file = dir / "checkpoint.h5";
  Outcome o;
  o.invariant = "stop at the first step after the injection, the last checkpoint's bytes unchanged, and resuming it "
                "reproduces the uninjected run bit for bit";
  std::string written;
  long checkpoint_step = -1;
  const auto stop = stop_of([&] {
    while (sim.step() < inject_at) {
      const long next = std::min(inject_at, (sim.step() / every + 1) * every);
      sim.run(next - sim.step());
      if (sim.step() % every == 0) {
        io::write_checkpoint(file, sim.capture());
        written = bytes_of(file);
        checkpoint_step = sim.step();
      }
    }
    ParticleStore& p = sim.mutable_particles();
    const std::size_t i = p.n_frozen + p.n_mobile() / 2;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (field == "position") p.x[i].x = nan;
    else if (field == "velocity") p.v[i].y = nan;
    else p.w[i].z = nan;
    sim.run(steps);
  });
  o.steps = sim.step();
  o.stopped = stop.has_value();
  o.diagnosis = stop.value_or("");
  const bool at_once = o.stopped && sim.step() == inject_at + 1 &&
                       o.diagnosis.find("non-finite") != std::string::npos;
  const bool intact = checkpoint_step > 0 && bytes_of(file) == written;
  bool resumes = false;
  if (intact) {
    Simulation resumed(io::read_checkpoint(file), sim.params());
    resumed.run(inject_at - checkpoint_step);
    reference.run(inject_at - reference.step());
    resumes = same_bits(resumed.particles().x, reference.particles().x) &&
              same_bits(resumed.particles().v, reference.particles().v) &&
              same_bits(resumed.particles().w, reference.particles().w);
  }
  std::filesystem::remove_all(dir);
  o.worst = static_cast<double>(sim.step() - inject_at);
  o.limit = 1.0;
  o.measured = {{"injected after step", static_cast<double>(inject_at)},
                {"stopped at step", static_cast<double>(sim.step())},
                {"last checkpoint at step", static_cast<double>(checkpoint_step)},
                {"checkpoint unchanged", intact ? 1.0 : 0.0},
                {"resumed run bitwise equal", resumes ? 1.0 : 0.0}};
  o.kept = at_once && intact && resumes;
  return o;
}

}  // namespace

Scenario nonfinite_injection_scenario() {
  return {"nonfinite_injection",
          "a NaN put into one grain mid-run, in a driven cell that checkpoints every steps/5",
          {{"field", true, 0.0, "velocity", "what gets the NaN: \"position\", \"velocity\" or \"spin\"",
            {"position", "velocity", "spin"}},
           {"split_radius", false, 4.0, "", "R_s, d (H = 0.6 R_s)"}},
          &inject};
}

}  // namespace dem::hard
