// A free frictional granular gas (no gravity, no walls, the paper's contact law): each pair force acts
// equally and oppositely (Newton's third law), so total momentum and total angular momentum
// (orbital + spin, since friction torques act at the contact point) are conserved to round-off.
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "support/assert_close.hpp"
#include "support/scenes.hpp"

namespace dem {
namespace {

ParticleStore gas(std::size_t n) {
  Rng rng(11);
  ParticleStore p;
  std::size_t placed = 0;
  for (int iz = 0; placed < n; ++iz)
    for (int iy = 0; iy < 8 && placed < n; ++iy)
      for (int ix = 0; ix < 8 && placed < n; ++ix) {
        const Vec3 x{1.05 * ix, 1.05 * iy, 1.05 * iz};
        const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        p.add(x, v, rng.uniform(0.9, 1.0), Family::mobile, static_cast<std::uint32_t>(placed));
        p.w.back() = {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        ++placed;
      }
  return p;
}

struct Totals {
  Vec3 momentum, angular;
};
Totals totals(const ParticleStore& p) {
  Totals t;
  for (std::size_t i = 0; i < p.size(); ++i) {
    t.momentum += p.mass[i] * p.v[i];
    t.angular += p.mass[i] * cross(p.x[i], p.v[i]) + (1.0 / p.inv_inertia[i]) * p.w[i];
  }
  return t;
}

TEST(GranularGas, ForcesSumToZeroAndMomentaAreConserved) {
  Simulation sim(gas(512), test::free_space(1e-4));
  const Totals before = totals(sim.particles());
  long contacts = 0;
  for (int k = 0; k < 200; ++k) {
    sim.run(10);
    contacts += sim.last_contacts().contacts;
    Vec3 f_sum, t_sum;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      f_sum += p.f[i];
      t_sum += cross(p.x[i], p.f[i]) + p.t[i];
    }
    // Round-off: forces are ~1e2 per contact, sums of ~1e3 terms.
    EXPECT_LT(norm(f_sum), 1e-9);
    EXPECT_LT(norm(t_sum), 1e-8);
  }
  EXPECT_GT(contacts, 100);  // the gas really collided
  const Totals after = totals(sim.particles());
  std::printf("[measured] |dP| = %.3g, |dL| = %.3g over 2000 steps, %ld contacts sampled\n",
              norm(after.momentum - before.momentum), norm(after.angular - before.angular), contacts);
  // Momenta are O(10); round-off over 2,000 steps stays far below 1e-9.
  EXPECT_LT(norm(after.momentum - before.momentum), 1e-9);
  EXPECT_LT(norm(after.angular - before.angular), 1e-9);
}

}  // namespace
}  // namespace dem
