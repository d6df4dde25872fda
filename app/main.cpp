// afsmc: the command-line front of the simulator (app/cli.cpp).
#include "afsmc_cli/cli.hpp"

int main(int argc, char** argv) {
  return afsmc::cli::run_command_line(argc, argv);
}
