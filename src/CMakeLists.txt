# afsmc::runs — every plant's make_run (afsmc/make_run.hpp): each plant's loop instantiated in the
# one translation unit of its folder, plants/NAME/run.cpp, so that what reads or writes scenarios
# never compiles a loop.
file(GLOB runs_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plants/*/run.cpp)
add_library(afsmc_runs STATIC ${runs_sources})
add_library(afsmc::runs ALIAS afsmc_runs)
set_target_properties(afsmc_runs PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME runs)
target_link_libraries(afsmc_runs PUBLIC afsmc::sim PRIVATE $<BUILD_INTERFACE:afsmc_build_flags>)

# afsmc::io — scenario files, output writers and figures (files, TOML, processes live here,
# never in the core). Its headers (afsmc_io/) need only the core; fmt, toml++ and oneTBB stay
# inside.
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)  # campaigns: tbb::parallel_for over runs
# A plant's figure hooks (plants/NAME/figures.cpp) draw with the figures' kit: compiled here.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${PROJECT_SOURCE_DIR}/plants/*/figures.cpp)
add_library(afsmc_io STATIC ${io_sources})
add_library(afsmc::io ALIAS afsmc_io)
# Position-independent, so that the Python extension (a shared object) can link it too; the
# numbers do not change (x86-64 without -march: no FMA contraction, whatever is inlined).
set_target_properties(afsmc_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(afsmc_io PROPERTIES EXPORT_NAME io)
target_include_directories(afsmc_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/io>
                                           $<INSTALL_INTERFACE:include>)
# toml++ is compiled header-only into scenario_reader.cpp (its checks made errors; decisions.md):
# its headers only, not the shared library.
target_include_directories(
  afsmc_io SYSTEM PRIVATE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
# The manifest of every output folder names the version (output_folder.cpp).
target_compile_definitions(afsmc_io PRIVATE AFSMC_VERSION="${PROJECT_VERSION}")
target_link_libraries(afsmc_io PUBLIC afsmc::sim afsmc::runs
                               PRIVATE fmt::fmt TBB::tbb $<BUILD_INTERFACE:afsmc_build_flags>)
