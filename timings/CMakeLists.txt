find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)

# One Google Benchmark executable per timings/timing_*.cpp (not part of the test run): the
# timings. ("Benchmark" in this project names the benchmark plants of docs/plants.md.)
file(GLOB timing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/timing_*.cpp)
foreach(source ${timing_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE afsmc::core afsmc::sim afsmc::io afsmc_build_flags
                                        Boost::headers fmt::fmt benchmark::benchmark
                                        benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE AFSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
