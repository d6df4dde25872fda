find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)

# One benchmark executable per bench/bench_*.cpp (not part of the test run).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE afsmc::core afsmc::sim afsmc::io afsmc_build_flags
                                        Boost::headers fmt::fmt benchmark::benchmark
                                        benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE AFSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
