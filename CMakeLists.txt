cmake_minimum_required(VERSION 3.25)
project(afsmc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Adaptive fuzzy sliding mode control of under-actuated nonlinear systems")

option(AFSMC_BUILD_TESTS "Build the unit tests" ON)
option(AFSMC_BUILD_TIMINGS "Build the timings (Google Benchmark: timings/)" ON)
option(AFSMC_BUILD_EXAMPLES "Build the numbered examples (run as tests)" ON)
option(AFSMC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AFSMC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(AFSMC_PYTHON "Build the Python package afsmc (pybind11; python/, docs/python.md)" ON)
option(AFSMC_FUZZ "Build the scenario fuzzer (libFuzzer: clang; preset fuzz, docs/fuzzing.md)" OFF)
if(AFSMC_FUZZ AND NOT (CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND AFSMC_BUILD_TESTS))
  message(FATAL_ERROR "AFSMC_FUZZ needs clang (libFuzzer) and AFSMC_BUILD_TESTS; the compiler "
                      "is ${CMAKE_CXX_COMPILER_ID}: use cmake --preset fuzz (clang++-14)")
endif()
# MPI campaigns (`mpirun -n P afsmc campaign ...`): on by default when an MPI is installed.
# Only MPI's C API is used (its C++ bindings are deprecated); FindMPI needs C for it.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  find_package(MPI QUIET COMPONENTS C)
endif()
option(AFSMC_WITH_MPI "Distribute campaigns over MPI ranks (needs an MPI, e.g. OpenMPI)" ${MPI_C_FOUND})
if(AFSMC_WITH_MPI AND NOT MPI_C_FOUND)
  find_package(MPI REQUIRED COMPONENTS C)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Warnings and sanitizers for everything built here (not for consumers of afsmc::core).
add_library(afsmc_build_flags INTERFACE)
target_compile_options(afsmc_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                   -Wno-sign-conversion)
# g++ 12 reports false positives: "maybe-uninitialized" inside Eigen's fixed-capacity storage,
# "restrict" on std::string concatenation (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(afsmc_build_flags INTERFACE -Wno-maybe-uninitialized -Wno-restrict)
endif()
if(AFSMC_WARNINGS_AS_ERRORS)
  target_compile_options(afsmc_build_flags INTERFACE -Werror)
endif()
if(AFSMC_SANITIZE)
  target_compile_options(afsmc_build_flags INTERFACE -fsanitize=address,undefined
                                                     -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(afsmc_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# afsmc::core — header-first control, plant and disturbance library; depends on Eigen only. Its
# headers: include/afsmc/ (the generic floors and the registry), plants/NAME/ (each plant:
# "plants/NAME/...", installed under include/afsmc/plants/).
add_library(afsmc_core INTERFACE)
add_library(afsmc::core ALIAS afsmc_core)
target_include_directories(
  afsmc_core INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                       $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>
                       $<INSTALL_INTERFACE:include/afsmc>)
target_link_libraries(afsmc_core INTERFACE Eigen3::Eigen)
target_compile_features(afsmc_core INTERFACE cxx_std_20)
set_target_properties(afsmc_core PROPERTIES EXPORT_NAME core)

# afsmc::sim — the sampled-data simulator and its analysis; adds Boost.Odeint (header-only).
find_package(Boost 1.74 REQUIRED)
add_library(afsmc_sim INTERFACE)
add_library(afsmc::sim ALIAS afsmc_sim)
set_target_properties(afsmc_sim PROPERTIES EXPORT_NAME sim)
target_link_libraries(afsmc_sim INTERFACE afsmc::core Boost::headers)

include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(app)

if(AFSMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(AFSMC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(AFSMC_BUILD_TIMINGS)
  add_subdirectory(timings)
endif()

if(AFSMC_PYTHON)
  add_subdirectory(python)
endif()

include(CMakePackageConfigHelpers)
# The core (header-only), the simulator (header-only), and the io and cli libraries with their
# headers: a program of its own (its own laws, its own plant) builds on all of them
# (examples/02_custom_law.cpp, tests/install_consumer).
install(DIRECTORY include/afsmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY plants/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/afsmc/plants
        FILES_MATCHING PATTERN "*.hpp")
foreach(floor scenario output study plot)
  install(DIRECTORY src/${floor}/afsmc_io DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(DIRECTORY app/afsmc_cli DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS afsmc_core afsmc_sim afsmc_runs afsmc_scenario afsmc_output afsmc_study afsmc_plot
                afsmc_io afsmc_cli EXPORT afsmcTargets)
set(AFSMC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/afsmc)
install(EXPORT afsmcTargets NAMESPACE afsmc:: DESTINATION ${AFSMC_CMAKE_DIR})
configure_package_config_file(cmake/afsmcConfig.cmake.in ${PROJECT_BINARY_DIR}/afsmcConfig.cmake
                              INSTALL_DESTINATION ${AFSMC_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/afsmcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/afsmcConfig.cmake ${PROJECT_BINARY_DIR}/afsmcConfigVersion.cmake
        DESTINATION ${AFSMC_CMAKE_DIR})
