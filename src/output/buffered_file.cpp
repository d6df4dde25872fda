#include "afsmc_io/buffered_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace afsmc::io {

BufferedFile::BufferedFile(std::filesystem::path file)
    : file_(std::move(file)), buffer_(kBufferSize) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", file_.string(), std::strerror(errno)));
}

BufferedFile::~BufferedFile() {
  if (fd_ >= 0) ::close(fd_);
}

void BufferedFile::write(std::string_view text) noexcept {
  while (!text.empty()) {
    if (used_ == buffer_.size()) flush();
    const std::size_t n = std::min(text.size(), buffer_.size() - used_);
    std::memcpy(buffer_.data() + used_, text.data(), n);
    used_ += n;
    text.remove_prefix(n);
  }
}

char* BufferedFile::reserve(std::size_t n) noexcept {
  if (buffer_.size() - used_ < n) flush();
  return buffer_.data() + used_;
}

void BufferedFile::commit(char* end) noexcept {
  used_ = static_cast<std::size_t>(end - buffer_.data());
}

void BufferedFile::flush() noexcept {
  std::size_t done = 0;
  while (error_ == 0 && done < used_) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
    if (n < 0) {
      if (errno != EINTR) error_ = errno;
      continue;
    }
    if (n == 0) error_ = EIO;  // no progress: never loop on it
    done += static_cast<std::size_t>(n);
  }
  used_ = 0;  // after a failure what follows is dropped: finish() reports it
}

void BufferedFile::finish() {
  if (fd_ < 0) throw std::logic_error("BufferedFile::finish: called twice");
  flush();
  const int closed = ::close(fd_);
  fd_ = -1;
  if (error_ == 0 && closed != 0) error_ = errno;
  if (error_ != 0)
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", file_.string(), std::strerror(error_)));
}

}  // namespace afsmc::io
