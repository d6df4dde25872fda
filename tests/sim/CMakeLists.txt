file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
afsmc_add_test(sim_tests SOURCES ${sim_test_sources} LIBS afsmc::sim afsmc::runs afsmc::scenario)
# The step loop of an assembled simulation allocates nothing (replaces the global operator new:
# its own executable, outside the glob).
afsmc_add_test(sim_no_alloc_test SOURCES step_loop_no_alloc.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
               LIBS afsmc::sim afsmc::io)
