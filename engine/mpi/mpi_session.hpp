// The process's MPI environment. With mpi_domain.cpp, the only code that includes mpi.h. MPI is started
// only when the process was launched by an MPI launcher (mpirun, srun): a plain `shear3d` call stays a
// serial program and pays no MPI start-up.
#pragma once

#include <memory>

#include "sim/domain.hpp"

namespace dem::mpi {

class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  bool active() const { return active_; }  // launched under an MPI launcher
  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  // The spatial decomposition over all processes (nullptr when not under a launcher).
  Domain* domain() const { return domain_.get(); }
  // Ends every process of the job with `code` (one process failing while others wait in a collective
  // must not hang the job).
  [[noreturn]] void abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0, ranks_ = 1;
  std::unique_ptr<Domain> domain_;
};

// Whether the environment says this process was started by an MPI launcher.
bool launched_by_mpi();

}  // namespace dem::mpi
