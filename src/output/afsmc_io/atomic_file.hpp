#pragma once

#include <filesystem>
#include <string_view>

namespace afsmc::io {

//! Writes `content` to `path` complete or not at all: into a temporary file beside it, flushed,
//! then renamed over `path` (atomic on POSIX). An interrupted run never leaves a file that looks
//! complete. Throws std::runtime_error naming the path on any failure (the temporary is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace afsmc::io
