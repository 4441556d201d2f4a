#include "mpi/mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>

#include "mpi/mpi_domain.hpp"

namespace dem::mpi {

bool launched_by_mpi() {
  // Open MPI's mpirun, PMIx launchers (Open MPI 5, Slurm's srun --mpi=pmix) and PMI-1/2 (srun, MPICH).
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(var)) return true;
  return false;
}

Session::Session(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  // Open MPI's shared-memory transport sends messages up to its eager limit (4 KiB by default) without
  // a handshake; a step's ghost motion is 10-100 KiB a neighbour. 64 KiB cut the exchange from 37-49 to
  // 20-26 us a step at R_s = 10 d on 2 processes (bench/README.md). The user's own setting wins.
  setenv("OMPI_MCA_btl_vader_eager_limit", "65536", 0);
  MPI_Init(&argc, &argv);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  domain_ = make_world_domain();
}

Session::~Session() {
  domain_.reset();
  if (active_) MPI_Finalize();
}

void Session::abort(int code) const {
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace dem::mpi
