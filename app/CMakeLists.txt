# afsmc::cli — the command line as a library (so that a program with its own laws is the same
# tool, examples/02_custom_law.cpp), and the afsmc executable.
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
add_library(afsmc_cli STATIC cli.cpp campaign_command.cpp)
add_library(afsmc::cli ALIAS afsmc_cli)
set_target_properties(afsmc_cli PROPERTIES EXPORT_NAME cli)
target_include_directories(afsmc_cli PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include>)
target_link_libraries(afsmc_cli PUBLIC afsmc::io PRIVATE CLI11::CLI11 TBB::tbb
                                       $<BUILD_INTERFACE:afsmc_build_flags>)
target_compile_definitions(afsmc_cli PRIVATE AFSMC_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                             AFSMC_VERSION="${PROJECT_VERSION}")
# Campaigns over MPI ranks: the only MPI code is process_group_mpi.cpp.
if(AFSMC_WITH_MPI)
  target_sources(afsmc_cli PRIVATE process_group_mpi.cpp)
  target_link_libraries(afsmc_cli PUBLIC MPI::MPI_C)
  # mpi.h without the deprecated C++ bindings.
  set_source_files_properties(process_group_mpi.cpp PROPERTIES COMPILE_DEFINITIONS
                              "OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1")
else()
  target_sources(afsmc_cli PRIVATE process_group_local.cpp)
endif()

add_executable(afsmc main.cpp)
target_link_libraries(afsmc PRIVATE afsmc::cli afsmc_build_flags)
install(TARGETS afsmc)
