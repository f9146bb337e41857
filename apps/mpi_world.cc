#include "apps/mpi_world.h"

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#ifdef SAFEGYM_WITH_MPI
#include <mpi.h>
#endif

namespace safegym::cli {
namespace {

// The world size mpirun (OpenMPI) or a PMI launcher (srun, MPICH) announced; none if no launcher started us.
std::optional<int> launcher_world_size() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* value = std::getenv(variable)) return std::atoi(value);
  }
  return std::nullopt;
}

}  // namespace

#ifdef SAFEGYM_WITH_MPI

MpiWorld::MpiWorld() {
  if (!launcher_world_size()) return;
  MPI_Init(nullptr, nullptr);
  initialized_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (initialized_) MPI_Finalize();
}

int MpiWorld::barrier_sum(int value) const {
  if (!initialized_) return value;
  int sum = 0;
  MPI_Allreduce(&value, &sum, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return sum;
}

#else

MpiWorld::MpiWorld() {
  if (const auto size = launcher_world_size(); size && *size > 1) {
    throw std::runtime_error("this safegym was built without MPI, but was started as one of " + std::to_string(*size) +
                             " MPI ranks; install libopenmpi-dev (scripts/setup.sh) and rebuild, or run "
                             "`safegym sweep --jobs N` without mpirun");
  }
}

MpiWorld::~MpiWorld() = default;

int MpiWorld::barrier_sum(int value) const { return value; }

#endif

}  // namespace safegym::cli
