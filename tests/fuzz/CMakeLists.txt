# The scenario fuzzer (docs/fuzzing.md). fuzz_one() (scenario_fuzzer.cpp) is linked twice:
#  - scenario_fuzz_replay, in every build with tests: the regressions and the seed corpus fed
#    to it without libFuzzer (CTest: fuzz_regressions, fuzz_corpus);
#  - scenario_fuzzer, with AFSMC_FUZZ (clang, the preset fuzz, scripts/fuzz.sh): libFuzzer.
add_executable(scenario_fuzz_replay replay_main.cpp scenario_fuzzer.cpp)
target_link_libraries(scenario_fuzz_replay PRIVATE afsmc::io afsmc_build_flags)
target_compile_definitions(scenario_fuzz_replay PRIVATE AFSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME fuzz_regressions
         COMMAND scenario_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
add_test(NAME fuzz_corpus COMMAND scenario_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

if(NOT AFSMC_FUZZ)
  return()
endif()

# What the fuzzer reaches, instrumented for coverage (fuzzer-no-link) and sanitized: the floor
# afsmc::scenario (src/scenario: the reader and writer) and every plant's make_run
# (plants/*/run.cpp: the reader assembles what it reads) compiled again, rather than the floors
# above it (outputs, studies, figures), which the fuzzer never calls and whose build would double
# the CI step's time.
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
add_library(afsmc_fuzz_flags INTERFACE)
target_compile_options(afsmc_fuzz_flags INTERFACE -fsanitize=address,undefined
                                                  -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(afsmc_fuzz_flags INTERFACE -fsanitize=address,undefined)
set(io ${PROJECT_SOURCE_DIR}/src/scenario)
file(GLOB fuzz_io_sources CONFIGURE_DEPENDS ${io}/*.cpp ${PROJECT_SOURCE_DIR}/plants/*/run.cpp)
add_library(afsmc_fuzz_io STATIC ${fuzz_io_sources})
target_include_directories(afsmc_fuzz_io PUBLIC ${io})
target_include_directories(
  afsmc_fuzz_io SYSTEM
  PRIVATE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(afsmc_fuzz_io PUBLIC afsmc::sim afsmc_fuzz_flags PRIVATE fmt::fmt
                                                                               afsmc_build_flags)
target_compile_options(afsmc_fuzz_io PRIVATE -fsanitize=fuzzer-no-link)

add_executable(scenario_fuzzer fuzzer_main.cpp scenario_fuzzer.cpp)
target_link_libraries(scenario_fuzzer PRIVATE afsmc_fuzz_io afsmc_fuzz_flags afsmc_build_flags)
target_compile_definitions(scenario_fuzzer PRIVATE AFSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer)
