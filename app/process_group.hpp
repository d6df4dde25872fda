#pragma once

#include <string>
#include <string_view>

#include "mpi_backend.hpp"

namespace afsmc::app {

//! The processes one campaign runs on: this process alone, or the ranks of the MPI job it was
//! started in. A process started by an MPI launcher (mpirun/mpiexec/srun: OMPI_COMM_WORLD_SIZE,
//! PMI_SIZE or PMIX_RANK in the environment) loads the MPI plugin (mpi_backend.hpp; built with
//! AFSMC_WITH_MPI) and joins MPI_COMM_WORLD (MPI_THREAD_FUNNELED: only the thread that made the
//! group calls MPI); a launched process that cannot load the plugin throws rather than fly the
//! whole campaign once per rank. Otherwise it is a group of one, and MPI is never loaded.
//! Not copyable; one per process.
class ProcessGroup {
 public:
  ProcessGroup();
  //! MPI_Finalize when it initialized MPI.
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int size() const noexcept { return size_; }
  //! Ranks on this machine (OMPI_COMM_WORLD_LOCAL_SIZE, else 1): they share its cores.
  [[nodiscard]] int local_size() const noexcept { return local_size_; }

  //! Collective: rank 0 receives the bytes of every rank, concatenated in rank order; the other
  //! ranks receive "". A group of one returns `local`.
  [[nodiscard]] std::string gather(std::string_view local);

  //! Collective: true on every rank when `local` is true on any rank.
  [[nodiscard]] bool any(bool local);

 private:
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
  const MpiBackend* mpi_ = nullptr;  // set once MPI is initialized
};

//! When this process is one of several ranks started by an MPI launcher (the launcher's world
//! size in the environment is not 1), its rank (0 when the launcher does not say); else -1.
//! The commands that do not split their work over ranks refuse to run there.
[[nodiscard]] int rank_among_several() noexcept;

}  // namespace afsmc::app
