file(GLOB study_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The floor afsmc::study alone: a test that needs a floor above it does not link.
afsmc_add_test(study_tests SOURCES ${study_test_sources} LIBS afsmc::study)
