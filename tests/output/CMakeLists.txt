file(GLOB output_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The floor afsmc::output alone: a test that needs a floor above it does not link.
afsmc_add_test(output_tests SOURCES ${output_test_sources} LIBS afsmc::output)
