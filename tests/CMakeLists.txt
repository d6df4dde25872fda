find_package(GTest REQUIRED)
find_package(Boost 1.74 REQUIRED)
include(GoogleTest)

# afsmc_add_test(NAME SOURCES... [LIBS ...]): one GoogleTest executable, its cases registered
# with CTest (discovered when ctest runs, so sanitizer builds do not run tests at build time).
function(afsmc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE afsmc::core afsmc_build_flags Boost::headers GTest::gtest
                                        GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE AFSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             $<$<BOOL:${AFSMC_SANITIZE}>:AFSMC_SANITIZED_BUILD>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)

add_subdirectory(plant)

add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(output)
add_subdirectory(study)
add_subdirectory(plot)
add_subdirectory(cli)
add_subdirectory(fuzz)

# The installed core, consumed by an outside project through find_package(afsmc). A packaging
# test: the release build runs it; the sanitizer build's libraries are never installed, and the
# code they hold is under the sanitizers in every other test.
if(NOT AFSMC_SANITIZE)
  add_test(NAME install_consumer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.sh ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/install_consumer)
  set_tests_properties(install_consumer PROPERTIES COST 30)
endif()
