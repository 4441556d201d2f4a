// How one simulation is shared among processes: each owns the grains in its subdomain and holds ghost
// copies of the grains other processes own within one interaction reach of it. The step loop calls
// these at fixed points (sim/simulation.cpp); a serial run has no Domain and pays nothing. The
// interface knows no transport: mpi/mpi_domain.cpp implements it with MPI.
//
// Every call is collective: all processes make it, in the same order, or none does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "neighbor/neighbor_list.hpp"
#include "particles/particle_store.hpp"

namespace dem {

// Where a process's time in the domain's calls went (wall seconds, waiting for slower processes
// included): the communication side of the cost model in bench/README.md.
struct DomainTimes {
  double ghost_updates = 0.0;    // update_ghosts: every step
  double reductions = 0.0;       // any / max / sum
  double redistribution = 0.0;   // rebalance, migrate, add_ghosts: at list builds
  double gathers = 0.0;          // gather: measurements, checkpoints
  long steps_exchanged = 0;      // update_ghosts calls
  double ghost_bytes = 0.0;      // sent by update_ghosts
};

class Domain {
 public:
  virtual ~Domain() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;

  // From a store every process holds identically (a run's start): cuts the space into subdomains
  // balanced on grain counts and keeps this process's grains.
  virtual void claim(ParticleStore& p) = 0;
  // Moves the cut planes to balance the grains the processes own now (no ghosts in p).
  virtual void rebalance(const ParticleStore& p) = 0;
  // Hands every owned grain whose centre is in another subdomain to its owner, with the contact
  // histories it takes part in. p has no ghosts; `history` is sorted by key, and stays so.
  virtual void migrate(ParticleStore& p, std::vector<HistoryEntry>& history) = 0;
  // Appends, as p.n_ghost ghosts, the grains of other processes whose centres are closer than `reach`
  // to this subdomain, and remembers where each came from for update_ghosts().
  virtual void add_ghosts(ParticleStore& p, double reach) = 0;
  // Copies the owners' current positions, velocities and spins onto the ghosts.
  virtual void update_ghosts(ParticleStore& p) = 0;

  // Returns once every process has called it.
  virtual void barrier() = 0;
  virtual bool any(bool local) = 0;
  // Bitwise or of `local` over the processes (several votes in one reduction).
  virtual unsigned flags(unsigned local) = 0;
  // The message of the lowest-ranked process whose `local` is not empty ("" if every one is empty):
  // how a failure seen by one process becomes every process's, with its diagnosis.
  virtual std::string first_failure(const std::string& local) = 0;
  virtual double max(double local) = 0;
  // Sums in rank order, so that the result does not depend on message timing.
  virtual double sum(double local) = 0;
  // Every process's owned grains, on every process: frozen grains first, each range in id order (the
  // order does not depend on the number of processes).
  virtual ParticleStore gather(const ParticleStore& p) = 0;
  // The union of the processes' history entries, sorted by key, one per key.
  virtual std::vector<HistoryEntry> gather(const std::vector<HistoryEntry>& local) = 0;

  virtual DomainTimes times() const = 0;  // since construction (not collective)
};

}  // namespace dem
