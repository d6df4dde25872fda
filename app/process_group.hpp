#pragma once

#include <string>
#include <string_view>

namespace afsmc::app {

//! The processes one campaign runs on: this process alone, or the ranks of the MPI job it was
//! started in. Built with AFSMC_WITH_MPI (process_group_mpi.cpp), a process started by an MPI
//! launcher (mpirun/mpiexec/srun: OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK in the
//! environment) joins MPI_COMM_WORLD (MPI_Init_thread, MPI_THREAD_FUNNELED: only the thread
//! that made the group calls MPI); otherwise — or without the option (process_group_local.cpp)
//! — it is a group of one, and MPI is never initialized. Not copyable; one per process.
class ProcessGroup {
 public:
  ProcessGroup();
  //! MPI_Finalize when it initialized MPI. (Trivial without MPI; one declaration for both.)
  ~ProcessGroup();  // NOLINT(performance-trivially-destructible)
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

  //! Whether this executable was built with MPI (AFSMC_WITH_MPI).
  [[nodiscard]] static bool built_with_mpi() noexcept;

 private:
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
  [[maybe_unused]] bool initialized_mpi_ = false;  // unused without MPI
};

}  // namespace afsmc::app
