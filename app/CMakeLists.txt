# afsmc::cli — the command line as a library (so that a program with its own laws is the same
# tool, examples/02_custom_law.cpp), and the afsmc executable.
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
add_library(afsmc_cli STATIC cli.cpp campaign_command.cpp tune_command.cpp stop_signals.cpp)
add_library(afsmc::cli ALIAS afsmc_cli)
set_target_properties(afsmc_cli PROPERTIES EXPORT_NAME cli)
target_include_directories(afsmc_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include>)
target_link_libraries(afsmc_cli PUBLIC afsmc::io PRIVATE CLI11::CLI11 TBB::tbb
                                       $<BUILD_INTERFACE:afsmc_build_flags>)
target_compile_definitions(afsmc_cli PRIVATE AFSMC_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                             AFSMC_VERSION="${PROJECT_VERSION}")
target_sources(afsmc_cli PRIVATE process_group.cpp)
target_link_libraries(afsmc_cli PRIVATE ${CMAKE_DL_LIBS})
# Campaigns over MPI ranks: MPI is a plugin (mpi_plugin.cpp, the only MPI code), loaded only by
# a process started by an MPI launcher, so no other command loads Open MPI (mpi_backend.hpp).
if(AFSMC_WITH_MPI)
  add_library(afsmc_mpi MODULE mpi_plugin.cpp)
  target_link_libraries(afsmc_mpi PRIVATE MPI::MPI_C afsmc_build_flags)
  # mpi.h without the deprecated C++ bindings; only afsmc_mpi_backend() exported.
  target_compile_definitions(afsmc_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  set_target_properties(afsmc_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/afsmc
                                             CXX_VISIBILITY_PRESET hidden)
  target_compile_definitions(
    afsmc_cli PRIVATE AFSMC_MPI_PLUGIN="$<TARGET_FILE_NAME:afsmc_mpi>"
                      AFSMC_MPI_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/afsmc")
  install(TARGETS afsmc_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/afsmc)
endif()

add_executable(afsmc main.cpp)
if(AFSMC_WITH_MPI)
  add_dependencies(afsmc afsmc_mpi)
endif()
target_link_libraries(afsmc PRIVATE afsmc::cli afsmc_build_flags)
install(TARGETS afsmc)
