file(GLOB plot_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The floor afsmc::plot alone: a test that needs a floor above it does not link.
afsmc_add_test(plot_tests SOURCES ${plot_test_sources} LIBS afsmc::plot)
