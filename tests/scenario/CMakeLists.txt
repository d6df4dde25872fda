file(GLOB scenario_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The floor afsmc::scenario alone: a test that needs a floor above it does not link.
afsmc_add_test(scenario_tests SOURCES ${scenario_test_sources} LIBS afsmc::scenario)
