#pragma once

namespace afsmc::cli {

//! The `afsmc` command line (run, check, compare, campaign, schema, trim, paper), as a library
//! call: a program that registers its own laws (afsmc::register_law) and then calls this is the
//! afsmc tool with those laws (examples/02_custom_law.cpp). Returns the exit status: 0 ok,
//! 2 bad input, 3 a run diverged, 130 interrupted (campaign), 1 anything else.
int run_command_line(int argc, char** argv);

}  // namespace afsmc::cli
