// ProcessGroup: a group of one, or the ranks of an MPI job through the MPI plugin.
#include "process_group.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace afsmc::app {

namespace {

namespace fs = std::filesystem;

bool started_by_mpi_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

#ifdef AFSMC_MPI_PLUGIN
// Where the plugin may be, in order: $AFSMC_MPI_PLUGIN; beside the executable's build tree or
// installation (<bin>/../lib/afsmc/); the installation's library directory.
std::vector<fs::path> plugin_candidates() {
  std::vector<fs::path> paths;
  if (const char* explicit_path = std::getenv("AFSMC_MPI_PLUGIN")) return {explicit_path};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back(exe.parent_path().parent_path() / "lib" / "afsmc" / AFSMC_MPI_PLUGIN);
  paths.push_back(fs::path(AFSMC_MPI_PLUGIN_INSTALL_DIR) / AFSMC_MPI_PLUGIN);
  return paths;
}

const MpiBackend& load_mpi_plugin() {
  std::string tried;
  for (const fs::path& path : plugin_candidates()) {
    // RTLD_GLOBAL: Open MPI's own components, dlopened by MPI_Init, resolve against libmpi.
    // Never closed: MPI stays loaded until the process exits.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle == nullptr) {
      tried += "\n  " + path.string() + ": " + dlerror();
      continue;
    }
    using Entry = const MpiBackend* (*)();
    auto* entry = reinterpret_cast<Entry>(dlsym(handle, "afsmc_mpi_backend"));
    if (entry == nullptr) throw std::runtime_error(path.string() + ": not the afsmc MPI plugin");
    return *entry();
  }
  throw std::runtime_error(
      "started by an MPI launcher, but the MPI plugin could not be loaded (set AFSMC_MPI_PLUGIN "
      "to its path):" +
      tried);
}
#else
[[noreturn]] const MpiBackend& load_mpi_plugin() {
  throw std::runtime_error(
      "started by an MPI launcher, but this afsmc was built without MPI (AFSMC_WITH_MPI=OFF): "
      "every rank would fly the whole campaign; run it without mpirun");
}
#endif

}  // namespace

ProcessGroup::ProcessGroup() {
  if (!started_by_mpi_launcher()) return;
  const MpiBackend& mpi = load_mpi_plugin();
  mpi.init(rank_, size_);
  mpi_ = &mpi;
  if (const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE"))
    local_size_ = std::max(1, std::atoi(local));
}

int rank_among_several() noexcept {
  if (!started_by_mpi_launcher()) return -1;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* size = std::getenv(v); size != nullptr && std::atoi(size) == 1) return -1;
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* rank = std::getenv(v)) return std::max(0, std::atoi(rank));
  return 0;
}

ProcessGroup::~ProcessGroup() {
  if (mpi_ != nullptr) mpi_->finalize();
}

std::string ProcessGroup::gather(std::string_view local) {
  if (size_ == 1) return std::string(local);
  return mpi_->gather(local, rank_, size_);
}

bool ProcessGroup::any(bool local) {
  if (size_ == 1) return local;
  return mpi_->any(local);
}

}  // namespace afsmc::app
