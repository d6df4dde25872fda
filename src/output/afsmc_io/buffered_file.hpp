#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

namespace afsmc::io {

//! A file written through one fixed buffer (64 KiB): memory does not grow with what is
//! written, and write() neither allocates nor throws. A write that fails (a full disk, a
//! file-size limit) is remembered — what follows is dropped — and finish() throws naming the
//! file and the error. The file is written in place: it belongs inside a staging folder
//! (OutputFolder), which is published whole or not at all.
class BufferedFile {
 public:
  static constexpr std::size_t kBufferSize = std::size_t{64} << 10;

  //! Creates (or truncates) `file`; std::runtime_error naming it when it cannot be opened.
  explicit BufferedFile(std::filesystem::path file);
  BufferedFile(const BufferedFile&) = delete;
  BufferedFile& operator=(const BufferedFile&) = delete;
  BufferedFile(BufferedFile&&) = delete;
  BufferedFile& operator=(BufferedFile&&) = delete;
  ~BufferedFile();  // closes the file if finish() was not called (no throw)

  void write(std::string_view text) noexcept;
  //! Room for at least n characters at the end of the buffer (flushing first if needed; n ≤
  //! kBufferSize): write them at the pointer, then commit(n').
  char* reserve(std::size_t n) noexcept;
  void commit(char* end) noexcept;

  //! Writes what is buffered and closes the file; std::runtime_error naming it if any write
  //! failed. Once.
  void finish();

  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }

 private:
  void flush() noexcept;

  std::filesystem::path file_;
  int fd_ = -1;
  int error_ = 0;  // errno of the first failed write
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace afsmc::io
