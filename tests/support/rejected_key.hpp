#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "afsmc_io/scenario_file.hpp"

//! Expects the scenario `file` with the overrides `sets` to be refused with a message that names
//! `key` (a failure if it is accepted).
inline void expect_rejected_naming(const std::filesystem::path& file,
                                   const std::vector<std::string>& sets, const std::string& key) {
  try {
    (void)afsmc::io::prepare_run(file, sets);
    ADD_FAILURE() << key << " accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}
