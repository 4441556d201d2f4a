// Uses the installed engine: a grain falling freely under gravity and a head-on collision of two Hertzian
// grains, each against its closed form; prints the numbers for tests/install/test_install.sh to check.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/revision.hpp"
#include "sim/simulation.hpp"

int main() {
  using namespace dem;
  std::printf("revision %s\n", code_revision());

  // Free fall from rest: velocity Verlet is exact for a constant force, z(t) = z0 - g t^2 / 2.
  {
    ParticleStore p;
    p.add({0.0, 0.0, 10.0}, {0.0, 0.0, 0.0}, 1.0, Family::mobile, 0);
    SimulationParams sp;
    sp.dt = 1.0e-3;
    Simulation sim(std::move(p), sp);
    sim.run(2000);
    const double t = sim.time(), z = sim.particles().x[0].z, exact = 10.0 - 0.5 * t * t;
    std::printf("free_fall t %.6f z %.15f exact %.15f abs_err %.3e\n", t, z, exact, std::abs(z - exact));
  }

  // Two equal grains head-on at relative speed v0, no damping or friction, no gravity: Hertz's largest
  // overlap delta_max = (5 m_eff v0^2 / (4 k_n))^(2/5) (d = 1, m_eff = m/2), and they part at -v0.
  {
    const double v0 = 1.0, gap = 1.0e-3;
    ParticleStore p;
    p.add({-(1.0 + gap) / 2, 0.0, 0.0}, {v0 / 2, 0.0, 0.0}, 1.0, Family::mobile, 0);
    p.add({(1.0 + gap) / 2, 0.0, 0.0}, {-v0 / 2, 0.0, 0.0}, 1.0, Family::mobile, 1);
    SimulationParams sp;
    sp.dt = 1.0e-5;  // ~1800 steps a contact
    sp.gravity = {0.0, 0.0, 0.0};
    sp.contact.gamma_n = 0.0;
    sp.contact.mu = sp.contact.mu_wall = 0.0;
    Simulation sim(std::move(p), sp);
    double max_overlap = 0.0;
    for (int k = 0; k < 4000; ++k) {
      sim.run(1);
      const auto& q = sim.particles();
      max_overlap = std::max(max_overlap, 1.0 - norm(q.x[1] - q.x[0]));
    }
    const double exact = std::pow(5.0 * 0.5 * v0 * v0 / (4.0 * sp.contact.k_n), 0.4);
    const double v_after = sim.particles().v[1].x - sim.particles().v[0].x;
    std::printf("hertz max_overlap %.9e exact %.9e rel_err %.3e v_rel_after %.9f\n", max_overlap, exact,
                std::abs(max_overlap - exact) / exact, v_after);
  }
}
