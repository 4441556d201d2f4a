// Small hand-built scenes for physics tests.
#pragma once

#include "sim/simulation.hpp"

namespace dem::test {

// Paper contact law, no gravity, no walls, given dt.
inline SimulationParams free_space(double dt) {
  SimulationParams s;
  s.dt = dt;
  s.gravity = {0.0, 0.0, 0.0};
  return s;
}

inline contact::ContactParams frictionless(double gamma_n) {
  contact::ContactParams c;
  c.gamma_n = gamma_n;
  c.mu = c.mu_wall = 0.0;
  return c;
}

}  // namespace dem::test
