// The spatial domain decomposition over MPI_COMM_WORLD (sim/domain.hpp): recursive coordinate
// bisection balanced on grain counts, grains and their histories migrating at list rebuilds, ghost
// motion exchanged with neighbouring subdomains every step.
#pragma once

#include <memory>

#include "sim/domain.hpp"

namespace dem::mpi {

// Requires MPI to be initialised (mpi::Session does it).
std::unique_ptr<Domain> make_world_domain();

}  // namespace dem::mpi
