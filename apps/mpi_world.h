// The MPI side of `safegym sweep`. Built with MPI (OpenMPI, found at configure time) a sweep started by mpirun is
// one rank of the world; without MPI, a process that mpirun started with more than one rank is an error, since it
// cannot coordinate with the other ranks.
#pragma once

namespace safegym::cli {

class MpiWorld {
 public:
  // Initialises MPI only when the process was started by mpirun/srun (OMPI_COMM_WORLD_SIZE or PMI_SIZE set);
  // otherwise this is a world of one rank and MPI is never touched.
  MpiWorld();
  ~MpiWorld();  // MPI_Finalize, if initialised
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool launched_by_mpi() const { return initialized_; }
  // Wait for every rank, then return the sum over ranks of `value` (e.g. failed runs).
  int barrier_sum(int value) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialized_ = false;
};

}  // namespace safegym::cli
