// A hook the step loop calls every `every` steps. Measurements, progress reports and snapshot writers
// implement it, so the simulation needs to know nothing about them.
#pragma once

namespace dem {

class Simulation;

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void observe(const Simulation& sim) = 0;
  // Whether observe() reads Simulation::all_particles(): a distributed run then gathers the grains
  // before calling it.
  virtual bool reads_grains() const { return true; }
};

}  // namespace dem
