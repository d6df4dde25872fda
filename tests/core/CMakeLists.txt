afsmc_add_test(core_tests
  SOURCES math_test.cpp fuzzy_test.cpp surface_test.cpp afsmc_test.cpp smc_test.cpp
          reduced_pitch_test.cpp pid_test.cpp integral_smc_test.cpp laws_test.cpp reference_signal_test.cpp
          afsmc_diagnostics_test.cpp
          chain_surface_test.cpp servo_compensator_test.cpp servo_chain_test.cpp)
afsmc_add_test(fuzzylite_oracle_test SOURCES fuzzylite_oracle_test.cpp LIBS fuzzylite)
afsmc_add_test(no_alloc_test SOURCES no_alloc_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
               LIBS afsmc::runs)
