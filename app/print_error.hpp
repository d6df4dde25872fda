#pragma once

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

namespace afsmc::app {

//! Prints "error: WHAT" on stderr and returns `status`: what every command's catch block does.
inline int print_error(const std::exception& e, int status) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return status;
}

//! Prints a figure report's message on stderr with the staging folder it was made in named as
//! the folder it is published to (`out`): a message never points at a folder that is gone.
inline void print_figure_message(std::string message, const std::filesystem::path& staging,
                                 const std::filesystem::path& out) {
  if (message.empty()) return;
  const std::string from = staging.string(), to = out.string();
  for (std::size_t at = message.find(from); at != std::string::npos;
       at = message.find(from, at + to.size()))
    message.replace(at, from.size(), to);
  std::fprintf(stderr, "%s\n", message.c_str());
}

}  // namespace afsmc::app
