// Stops a run that has left its stable regime, with a diagnosis instead of silent garbage.
// Checked every step (cheap: the maxima come out of loops that run anyway): any NaN/Inf speed, a speed
// above max_speed, an overlap above max_overlap_ratio * d. Checked at every neighbour rebuild: a mobile
// grain outside the cell (beyond the cylinder wall or below the floor).
// The diagnosis names the cause it can see: a mobile grain that touches frozen grains of both families
// (rotating and resting) or has sunk below the bottom layer's top is being ground at the split, which no
// time step cures, so no time step is proposed then.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "contact/contact_params.hpp"
#include "integrate/velocity_verlet.hpp"
#include "particles/particle_store.hpp"
#include "sim/contact_stats.hpp"
#include "walls/wall_set.hpp"

namespace dem {

struct GuardParams {
  double max_overlap_ratio = 0.05;  // delta / d
  double max_speed = 20.0;          // d / tau; nothing in a settled, sheared cell comes near it
  double escape_margin = 1.0;       // d beyond a wall before a grain counts as escaped
  // z of the top of the frozen bottom layer (set by the scene, not a spec key): a mobile grain with its
  // centre below it has sunk into the layer.
  double bottom_top = -std::numeric_limits<double>::infinity();
};

class StabilityGuard {
 public:
  StabilityGuard(GuardParams params, const contact::ContactParams& contact, const walls::WallSet& walls)
      : params_(params), contact_(contact), walls_(walls) {}

  // Throws StabilityError with a diagnosis if this step broke a limit.
  void check_step(const ParticleStore& p, long step, double dt, const integrate::SpeedReport& speed,
                  const ContactStats& contacts) const;
  void check_containment(const ParticleStore& p, long step, double dt) const;
  const GuardParams& params() const { return params_; }

  // Hertz contact time for an impact at relative speed v (Hertz 1882; e.g. Johnson, Contact Mechanics,
  // Sec. 11.4): with F = k_n delta^{3/2} / sqrt(d), delta_max = (5 m_eff v^2 sqrt(d) / (4 k_n))^{2/5}
  // and t_c = 2.9432 delta_max / v.  For the Hookean law t_c = pi sqrt(m_eff / k_n).
  static double contact_time(const contact::ContactParams& c, double v, double m_eff, double d);

 private:
  // The mobile one of grains a, b if it is being ground at the split (see above).
  std::optional<std::size_t> ground_at_split(const ParticleStore& p, std::size_t a, std::optional<std::size_t> b) const;
  [[noreturn]] void fail(const std::string& what, const ParticleStore& p, long step, double dt,
                         std::size_t a, std::optional<std::size_t> b, double speed) const;
  GuardParams params_;
  contact::ContactParams contact_;
  walls::WallSet walls_;
};

}  // namespace dem
