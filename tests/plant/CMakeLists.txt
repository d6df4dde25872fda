afsmc_add_test(plant_tests
  SOURCES coefficients_test.cpp remus100_test.cpp parameters_test.cpp trim_test.cpp
          fin_actuator_test.cpp gauss_markov_test.cpp ocean_current_test.cpp)
# Replaces the global operator new: its own executable.
afsmc_add_test(plant_no_alloc_test SOURCES no_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
# The benchmark plants' physics against closed forms (energy, linearization, Euler–Lagrange), and
# every plant folder's own tests (plants/NAME/*_test.cpp).
file(GLOB plant_folder_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plants/*/*_test.cpp)
afsmc_add_test(plant_physics_test SOURCES chain_physics_test.cpp ${plant_folder_tests})
