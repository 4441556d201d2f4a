// The step loop: velocity Verlet, prescribed drive, Verlet-list maintenance with spatial sorting,
// force evaluation and the stability guard. Knows nothing of files, specs or MPI: a run shared among
// processes goes through a Domain (sim/domain.hpp), whose calls sit at fixed points of the loop.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "contact/contact_params.hpp"
#include "integrate/rotating_drive.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particle_store.hpp"
#include "sim/contact_stats.hpp"
#include "sim/domain.hpp"
#include "sim/energy_budget.hpp"
#include "sim/force_field.hpp"
#include "sim/observer.hpp"
#include "sim/stability_guard.hpp"
#include "walls/wall_set.hpp"

namespace dem {

struct SimulationParams {
  double dt = 1.0e-4;              // tau
  Vec3 gravity{0.0, 0.0, -1.0};    // g
  double skin = 0.2;               // Verlet skin, d
  int sort_every_rebuilds = 20;    // reorder grains by cell every this many list builds (0: never)
  contact::ContactParams contact;
  walls::WallSet walls;
  GuardParams guard;
};

// The complete dynamical state of a simulation: restoring it continues the run bit for bit (the same
// forces for the next half kick, the same list, rebuild and re-sort schedule, contact histories, drive).
struct SimulationState {
  ParticleStore particles;
  long step = 0;
  integrate::RotatingDrive drive;
  NeighborListState neighbors;
  long rebuilds_since_sort = 0;
  std::optional<EnergyBudget> energy;  // kept only if the run keeps an energy budget
};

class Simulation {
 public:
  Simulation(ParticleStore particles, SimulationParams params);
  // Continues from a captured state; `params` must be those of the captured run.
  Simulation(SimulationState state, SimulationParams params);
  SimulationState capture() const;

  // Advances n steps, calling each observer every `every` steps (counted on the global step number).
  void run(long n_steps);

  // Shares the run among the processes of `domain` from here on. Every process must hold the same
  // simulation (built or read identically); each then keeps the grains of its subdomain plus ghosts.
  // Collective, as is everything below marked so once a domain is attached.
  void distribute(Domain& domain);
  bool distributed() const { return domain_ != nullptr; }
  const Domain* domain() const { return domain_; }
  // Collective: re-cuts the subdomains and rebuilds the lists from the current grains alone, so that
  // a run continued from a capture taken here matches the uninterrupted run bit for bit (the same
  // number of processes). Serial: nothing.
  void realign();
  // Collective: every grain, on every process, frozen first and each range in id order (serial: the
  // store as it is).
  ParticleStore collect() const;
  // The grains observers measure: all of them. Serial, the store; distributed, the grains gathered for
  // this step's observers (valid only inside Observer::observe).
  const ParticleStore& all_particles() const { return domain_ ? view_ : p_; }
  // Collective: whether `local` holds on any process.
  bool any_process(bool local) const { return domain_ ? domain_->any(local) : local; }
  // Grains in the whole simulation (constant between reset_particles calls).
  std::size_t total_grains() const { return total_grains_; }
  void add_observer(Observer* obs, long every);
  void clear_observers() { observers_.clear(); }

  // Starts (or restarts) the bottom's rotation at angular velocity omega from the current step.
  void start_drive(double omega);
  void stop_drive();

  // Replaces the grain set (e.g. after trimming); forces and lists are recomputed, contact histories
  // of the grains that remain are kept.
  void reset_particles(ParticleStore particles);
  // The same for the grains it holds: lists rebuilt with this simulation's skin (a state made elsewhere),
  // forces recomputed, histories kept. No copy of the grains is made.
  void relist_particles();

  // The grains this process holds: all of them in a serial run; distributed, the owned grains followed
  // by ghosts (ParticleStore::n_ghost).
  const ParticleStore& particles() const { return p_; }
  // Direct access for setting up states (tests, restarts). Changing positions by more than skin/2
  // requires refresh() before the next step. Never reorder through it: use reorder().
  ParticleStore& mutable_particles() { return p_; }
  // Rebuilds the neighbour list after external changes to the grains' positions. Contact histories
  // and the last step's forces are kept (the next step recomputes forces as usual), so a refresh
  // does not perturb the trajectory.
  void refresh();
  // Forgets every grain-grain contact history (tests use it to show what losing history does).
  void clear_contact_history();
  // Reorders the grains in memory (new index k takes old index order[k]; frozen grains stay in front),
  // keeping contact histories.
  void reorder(const std::vector<std::uint32_t>& order);
  const SimulationParams& params() const { return params_; }
  const integrate::RotatingDrive& drive() const { return drive_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const ForceField& forces() const { return *forces_; }
  const ContactStats& last_contacts() const { return contacts_; }
  long step() const { return step_; }
  double time() const { return static_cast<double>(step_) * params_.dt; }
  long neighbor_builds() const { return neighbors_.builds(); }
  double kinetic_energy_per_mobile() const;  // translational + rotational, m g d (collective)

  // Keeps an energy budget from the next step on (sim/energy_budget.hpp): the forces then come from the
  // one-contact path, the same bits at a measured price. Serial runs only, for now.
  void enable_energy_budget();
  const EnergyBudget* energy_budget() const { return budget_ ? &*budget_ : nullptr; }

 private:
  void prepare(const std::vector<HistoryEntry>* history = nullptr);  // new grain set: list, prime forces
  void hold_rotating_grains();
  void relist();              // sort, list, keep histories and forces
  void restart_lists(const std::vector<HistoryEntry>& history);  // after the grain set changed
  void rebuild();
  void sort_by_cell();
  void run_distributed(long n_steps);
  // Distributed: a failure one process saw (its diagnosis in `mine`, empty elsewhere) thrown on every
  // process, at the same point, with the first failing process's diagnosis.
  [[noreturn]] void fail_together(const std::string& mine);
  // Distributed: runs `check` (a guard check) and makes its verdict every process's.
  template <class Check>
  void check_together(Check check);
  // Distributed: ghosts dropped, the cuts moved (if `recut`), grains handed to their owners, lists rebuilt.
  void redistribute(std::vector<HistoryEntry> history, bool recut);
  // Distributed: lists rebuilt after the grains changed hands (p_ has no ghosts).
  void finish_redistribution(const std::vector<HistoryEntry>& history);
  std::size_t count_grains() const;

  ParticleStore p_;
  SimulationParams params_;
  std::unique_ptr<ForceField> forces_;
  NeighborList neighbors_;
  StabilityGuard guard_;
  integrate::RotatingDrive drive_;
  ContactStats contacts_;
  std::optional<EnergyBudget> budget_;
  contact::ContactEnergy tally_;  // the step's contact energy flows (budget only)
  long step_ = 0;
  long rebuilds_since_sort_ = 0;
  Domain* domain_ = nullptr;
  std::size_t total_grains_ = 0;
  bool restored_ = false;       // constructed from a captured state and not stepped since
  mutable ParticleStore view_;  // distributed: all grains, gathered for the observers
  struct Hook {
    Observer* obs;
    long every;
  };
  std::vector<Hook> observers_;
};

}  // namespace dem
