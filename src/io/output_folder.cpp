#include "afsmc_io/output_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <stdio.h>  // NOLINT(modernize-deprecated-headers): renameat2 (glibc ≥ 2.28)
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace afsmc::io {

namespace fs = std::filesystem;

namespace {

fs::path beside(const fs::path& target, std::string_view suffix) {
  return target.parent_path() / fmt::format(".{}.{}", target.filename().string(), suffix);
}

[[noreturn]] void fail(const std::string& what, const fs::path& p, int error) {
  throw std::runtime_error(fmt::format("{} {}: {}", what, p.string(), std::strerror(error)));
}

}  // namespace

namespace {
fs::path normalized(const fs::path& target) {
  return target.filename().empty() ? target.parent_path() : target;  // "out/x/" → "out/x"
}
}  // namespace

fs::path OutputFolder::staging_for(const fs::path& target) {
  return beside(normalized(target), "staging");
}

OutputFolder::OutputFolder(const fs::path& target) : target_(normalized(target)) {
  if (target_.empty() || target_.filename() == "." || target_.filename() == "..")
    throw std::runtime_error(
        fmt::format("{}: not a folder one can write outputs into", target_.string()));
  std::error_code ec;
  const fs::path parent = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  fs::create_directories(parent, ec);
  if (ec) fail("cannot create the output folder's parent", parent, ec.value());
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
    throw std::runtime_error(fmt::format("{}: exists and is not a folder", target_.string()));
  lock_ = beside(target_, "lock");
  staging_ = staging_for(target_);
  lock_fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) fail("cannot create the lock", lock_, errno);
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (error == EWOULDBLOCK)
      throw OutputFolderBusy(
          fmt::format("{}: another afsmc process is writing this output folder (lock {})",
                      target_.string(), lock_.string()));
    fail("cannot lock", lock_, error);
  }
  // What a killed process left: nobody else can be writing it now.
  fs::remove_all(staging_, ec);
  fs::remove_all(beside(target_, "old"), ec);
  fs::create_directory(staging_, ec);
  if (ec) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    fail("cannot create the staging folder", staging_, ec.value());
  }
}

OutputFolder::~OutputFolder() {
  std::error_code ec;
  if (!published_) fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock; the lock file stays (harmless)
}

void OutputFolder::publish() {
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    // Atomic: the target is never absent nor half-written; the old outputs land in staging.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      published_ = true;
      fs::remove_all(staging_, ec);  // the previous outputs
      return;
    }
    if (errno != EINVAL && errno != ENOSYS)
      fail("cannot put the new outputs in place of", target_, errno);
    // A file system without the exchange: move the old outputs aside first (a killed process
    // leaves them as .NAME.old, which the next one removes).
    const fs::path old = beside(target_, "old");
    fs::remove_all(old, ec);
    if (::rename(target_.c_str(), old.c_str()) != 0) fail("cannot move aside", target_, errno);
    if (::rename(staging_.c_str(), target_.c_str()) != 0) fail("cannot publish", target_, errno);
    published_ = true;
    fs::remove_all(old, ec);
    return;
  }
  if (::rename(staging_.c_str(), target_.c_str()) != 0) fail("cannot publish", target_, errno);
  published_ = true;
}

std::string safe_folder_name(std::string_view name, std::string_view fallback) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    out += (c == '/' || c == '\\' || u < 0x20 || u == 0x7f) ? '_' : c;
  }
  // No hidden names, no "." or "..".
  for (char& c : out) {
    if (c != '.') break;
    c = '_';
  }
  if (out.empty())
    return fallback.empty() ? std::string("scenario") : safe_folder_name(fallback, "");
  return out;
}

}  // namespace afsmc::io
