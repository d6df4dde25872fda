# afsmc::runs — every plant's make_run (afsmc/make_run.hpp): each plant's loop instantiated in the
# one translation unit of its folder, plants/NAME/run.cpp, so that what reads or writes scenarios
# never compiles a loop.
file(GLOB runs_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plants/*/run.cpp)
add_library(afsmc_runs STATIC ${runs_sources})
add_library(afsmc::runs ALIAS afsmc_runs)
set_target_properties(afsmc_runs PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME runs)
target_link_libraries(afsmc_runs PUBLIC afsmc::sim PRIVATE $<BUILD_INTERFACE:afsmc_build_flags>)

# The io floors, each a library whose headers (src/FLOOR/afsmc_io/) need only the floors below
# it and the core; fmt, toml++ and oneTBB stay inside. From the bottom up (docs/architecture.md):
#   afsmc::scenario  scenario files: the TOML reader (toml++) and writer, numbers as text
#   afsmc::output    what a run writes: its folder, trajectory.csv, metrics.json, the acceptance
#   afsmc::study     what flies many runs: compare, campaigns, sweeps, statistics, the MPI codec
#   afsmc::plot      figures (gnuplot scripts and the processes that draw them), over the others;
#                    a plant's figure hooks (plants/NAME/figures.cpp) are compiled here
# and afsmc::io, all four. Position-independent, so that the Python extension (a shared object)
# can link them too; the numbers do not change (x86-64 without -march: no FMA contraction,
# whatever is inlined).
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)  # campaigns: tbb::parallel_for over runs
find_package(NLopt REQUIRED)  # afsmc tune: its derivative-free optimizers (docs/decisions.md)

# afsmc_io_floor(NAME SOURCES... PUBLIC_LIBS... ): the library afsmc::NAME from src/NAME/.
function(afsmc_io_floor name)
  cmake_parse_arguments(FLOOR "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(afsmc_${name} STATIC ${FLOOR_SOURCES})
  add_library(afsmc::${name} ALIAS afsmc_${name})
  set_target_properties(afsmc_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  target_include_directories(afsmc_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}>
                                                  $<INSTALL_INTERFACE:include>)
  target_link_libraries(afsmc_${name} PUBLIC ${FLOOR_PUBLIC}
                                      PRIVATE fmt::fmt ${FLOOR_PRIVATE} $<BUILD_INTERFACE:afsmc_build_flags>)
endfunction()

file(GLOB scenario_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*.cpp)
afsmc_io_floor(scenario SOURCES ${scenario_sources} PUBLIC afsmc::sim afsmc::runs)
# toml++ is compiled header-only into scenario_reader.cpp (its checks made errors; decisions.md):
# its headers only, not the shared library.
target_include_directories(
  afsmc_scenario SYSTEM
  PRIVATE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)

file(GLOB output_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/output/*.cpp)
afsmc_io_floor(output SOURCES ${output_sources} PUBLIC afsmc::scenario)
# The manifest of every output folder names the version (output_folder.cpp).
target_compile_definitions(afsmc_output PRIVATE AFSMC_VERSION="${PROJECT_VERSION}")

file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/study/*.cpp)
afsmc_io_floor(study SOURCES ${study_sources} PUBLIC afsmc::output PRIVATE TBB::tbb NLopt::nlopt)

file(GLOB plot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plot/*.cpp
     ${PROJECT_SOURCE_DIR}/plants/*/figures.cpp)
afsmc_io_floor(plot SOURCES ${plot_sources} PUBLIC afsmc::study)

add_library(afsmc_io INTERFACE)
add_library(afsmc::io ALIAS afsmc_io)
set_target_properties(afsmc_io PROPERTIES EXPORT_NAME io)
target_link_libraries(afsmc_io INTERFACE afsmc::scenario afsmc::output afsmc::study afsmc::plot)
