# Numbered examples; each is built and run as a test (it returns non-zero when it fails).
# 01 uses the header-only core; 02 (a user's own law) the io and cli libraries as well, and is
# also built against the installed package (tests/install_consumer).
file(GLOB example_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*.cpp)
foreach(source ${example_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE afsmc::cli afsmc_build_flags)
  if(AFSMC_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND example_${name})
  endif()
endforeach()
if(AFSMC_BUILD_TESTS)
  # The user's law through the same command line: run, compare, schema.
  set(law $<TARGET_FILE:example_02_custom_law>)
  set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)
  add_test(NAME example.02_custom_law.run
           COMMAND ${expect} 0 "acceptance passed" ${law} run
                   ${PROJECT_SOURCE_DIR}/scenarios/robust-nominal.toml --no-figures
                   --out ${CMAKE_CURRENT_BINARY_DIR}/02_run --set depth.controller=super_twisting)
  add_test(NAME example.02_custom_law.compare
           COMMAND ${expect} 0 "super_twisting/afsmc \\| finished \\| yes" ${law} compare
                   ${PROJECT_SOURCE_DIR}/scenarios/robust-disturbed.toml --no-figures
                   --out ${CMAKE_CURRENT_BINARY_DIR}/02_compare
                   --controllers afsmc,super_twisting/afsmc)
  add_test(NAME example.02_custom_law.schema
           COMMAND ${expect} 0 "\\[depth\\.super_twisting\\]" ${law} schema)
  add_test(NAME example.02_custom_law.bad_gain
           COMMAND ${expect} 2 "--set depth.super_twisting.k2=-1: depth.super_twisting.k2: must be > 0"
                   ${law} check ${PROJECT_SOURCE_DIR}/scenarios/robust-nominal.toml
                   --set depth.controller=super_twisting --set depth.super_twisting.k2=-1)
endif()
