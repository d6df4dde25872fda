# A project that uses an installed afsmc: find_package(afsmc), the header-only core (main.cpp,
# a controller step as on a vehicle computer), and the io and cli libraries (the repository's
# examples/02_custom_law.cpp: a user's own law flown through the library's loop and command line).
cmake_minimum_required(VERSION 3.25)
project(afsmc_consumer LANGUAGES CXX)
find_package(afsmc 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE afsmc::core)
add_executable(custom_law ${CMAKE_CURRENT_SOURCE_DIR}/../../examples/02_custom_law.cpp)
target_link_libraries(custom_law PRIVATE afsmc::cli)
