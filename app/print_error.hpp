#pragma once

#include <cstdio>
#include <exception>

namespace afsmc::app {

//! Prints "error: WHAT" on stderr and returns `status`: what every command's catch block does.
inline int print_error(const std::exception& e, int status) {
  std::fprintf(stderr, "error: %s\n", e.what());
  return status;
}

}  // namespace afsmc::app
