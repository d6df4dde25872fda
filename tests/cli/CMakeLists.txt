# Command-line tests: exit statuses, error messages, reproducible outputs, the main job.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(bad_dir ${PROJECT_SOURCE_DIR}/tests/data/bad)

# Every malformed scenario: exit 2 and a message FILE:LINE:COLUMN: KEY.
file(GLOB bad_files CONFIGURE_DEPENDS ${bad_dir}/*.toml)
foreach(file ${bad_files})
  get_filename_component(name ${file} NAME_WE)
  file(STRINGS ${file} first LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect: ([0-9]+) (.*)$" "\\1" line "${first}")
  string(REGEX REPLACE "^# expect: ([0-9]+) (.*)$" "\\2" key "${first}")
  string(REGEX REPLACE "([][.()])" "\\\\\\1" key_re "${key}")
  add_test(NAME cli.bad.${name}
           COMMAND ${expect} 2 "${name}\\.toml:${line}:[0-9]+: ${key_re}: " $<TARGET_FILE:afsmc> check ${file})
endforeach()

add_test(NAME cli.missing_file COMMAND ${expect} 2 "no/such\\.toml.*cannot open" $<TARGET_FILE:afsmc> check no/such.toml)
add_test(NAME cli.bad_set COMMAND ${expect} 2 "--set depth\\.k1=-2: depth\\.k1: must be > 0"
         $<TARGET_FILE:afsmc> run ${PROJECT_SOURCE_DIR}/scenarios/paper-nominal.toml --set depth.k1=-2)
add_test(NAME cli.unknown_option COMMAND ${expect} 2 "" $<TARGET_FILE:afsmc> run --frobnicate)
add_test(NAME cli.no_command COMMAND ${expect} 2 "" $<TARGET_FILE:afsmc>)
add_test(NAME cli.unknown_command COMMAND ${expect} 2 "'rnu' is not a command; did you mean 'run'" $<TARGET_FILE:afsmc> rnu x.toml)
add_test(NAME cli.version COMMAND ${expect} 0 "^afsmc [0-9]+\\.[0-9]+\\.[0-9]+$" $<TARGET_FILE:afsmc> --version)
add_test(NAME cli.help COMMAND ${expect} 0 "paper +reproduce" $<TARGET_FILE:afsmc> --help)
add_test(NAME cli.check_prints_resolved
         COMMAND ${expect} 0 "alpha1 = 10\\.0" $<TARGET_FILE:afsmc> check ${PROJECT_SOURCE_DIR}/scenarios/paper-nominal.toml)
add_test(NAME cli.diverged_exit_3
         COMMAND ${expect} 3 "diverged" $<TARGET_FILE:afsmc> run ${PROJECT_SOURCE_DIR}/scenarios/paper-nominal.toml
                 --no-figures --out ${CMAKE_CURRENT_BINARY_DIR}/diverged --set depth.controller=fixed
                 --set depth.fixed.command=13 --set vehicle.coefficients.Mqq=0 --set vehicle.coefficients.Muq=20)
# A run that finishes and fails its acceptance exits 4 with its outputs published: servo-lag's
# heading limit-cycles by about ±4° to the end of the run (inside ±1° at some last samples, which
# the old "at the end" rule passed); the final 50 s window catches it for both laws.
add_test(NAME cli.acceptance_failed_exit_4
         COMMAND ${expect} 4 "heading NOT held from 150\\.0 s\\); outputs in .*servo_lag/smc" $<TARGET_FILE:afsmc> compare
                 ${PROJECT_SOURCE_DIR}/scenarios/servo-lag.toml --controllers afsmc,smc --no-figures
                 --force --out ${CMAKE_CURRENT_BINARY_DIR}/servo_lag)
# The old rule (hold_s = 0: within tolerance at the last sample) passes the SMC's cycle there.
add_test(NAME cli.acceptance_old_rule_passes_the_limit_cycle
         COMMAND ${expect} 0 "acceptance passed \\(depth held from [0-9.]+ s, heading held from 19[0-9.]+ s\\)"
                 $<TARGET_FILE:afsmc> run ${PROJECT_SOURCE_DIR}/scenarios/servo-lag.toml --no-figures --force
                 --out ${CMAKE_CURRENT_BINARY_DIR}/servo_lag_old_rule --set acceptance.hold_s=0
                 --set depth.controller=smc --set heading.controller=smc)
# A non-finite value is never data: s_pitch = -inf from the first sample ends the run (exit 3)
# before any row is written.
add_test(NAME cli.non_finite_is_divergence
         COMMAND ${expect} 3 "diverged at t = 0.00 s: s_pitch is not finite" $<TARGET_FILE:afsmc> run
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-nominal.toml --no-figures
                 --out ${CMAKE_CURRENT_BINARY_DIR}/non_finite --set depth.k1=1e308)
add_test(NAME cli.reproducible_outputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reproducible_outputs.sh $<TARGET_FILE:afsmc>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-disturbed.toml ${CMAKE_CURRENT_BINARY_DIR}/repro)
# The main job, as a user runs it: all four cases, figures and summary.
add_test(NAME cli.paper
         COMMAND ${expect} 0 "robust-disturbed \\| finished" $<TARGET_FILE:afsmc> paper --out ${CMAKE_CURRENT_BINARY_DIR}/paper)
set_tests_properties(cli.paper PROPERTIES TIMEOUT 600 COST 50)
add_test(NAME cli.trim COMMAND ${expect} 0 "delta_s = +-9\\.338 deg" $<TARGET_FILE:afsmc> trim)
add_test(NAME cli.trim_bad_coefficient
         COMMAND ${expect} 2 "vehicle\\.coefficients\\.Bb: unknown REMUS 100 coefficient.*did you mean \"B" $<TARGET_FILE:afsmc> trim --set vehicle.coefficients.Bb=300)
add_test(NAME cli.compare_same_disturbance
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh $<TARGET_FILE:afsmc>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-disturbed.toml ${CMAKE_CURRENT_BINARY_DIR}/compare)
add_test(NAME cli.compare_no_controllers
         COMMAND ${expect} 2 "name at least one controller" $<TARGET_FILE:afsmc> compare
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-nominal.toml --controllers , --no-figures
                 --out ${CMAKE_CURRENT_BINARY_DIR}/compare_none)
# trim is the REMUS's: another plant's scenario gets a message naming its plant key.
# The registry's plants, one name per line in its order (what scripts loop over).
add_test(NAME cli.list_plants
         COMMAND bash -c "names=$($0 schema --list-plants) && test \"$(head -n 1 <<<\"$names\")\" = remus100 && test $(wc -l <<<\"$names\") -ge 4 && for n in $names; do $0 schema --plant $n > /dev/null || exit 1; done"
                 $<TARGET_FILE:afsmc>)
# The generic floors name no plant: a plant's figures and commands come through its hooks.
add_test(NAME layout.generic_code_names_no_plant
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/generic_code_names_no_plant.sh $<TARGET_FILE:afsmc>
                 ${PROJECT_SOURCE_DIR})
add_test(NAME cli.trim_other_plant
         COMMAND ${expect} 2 "ball-beam.toml:[0-9]+:[0-9]+: plant: is \"ball_beam\": it has no trim to solve .*afsmc trim solves that of remus100" $<TARGET_FILE:afsmc> trim
                 ${PROJECT_SOURCE_DIR}/scenarios/ball-beam.toml)
add_test(NAME cli.compare_unknown_controller
         COMMAND ${expect} 2 "--controllers afsmx: --controllers: 'afsmx' for the depth channel: \"afsmx\" is not one of.*did you mean \"afsmc\"" $<TARGET_FILE:afsmc> compare
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-nominal.toml --controllers afsmx --no-figures
                 --out ${CMAKE_CURRENT_BINARY_DIR}/compare_unknown)
# Monte Carlo campaigns (small and short: seconds each).
set(disturbed ${PROJECT_SOURCE_DIR}/scenarios/paper-disturbed.toml)
add_test(NAME cli.campaign_thread_determinism
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_determinism.sh $<TARGET_FILE:afsmc> ${disturbed}
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_determinism)
add_test(NAME cli.campaign_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_bad_input.sh $<TARGET_FILE:afsmc> ${disturbed}
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_bad_input)
add_test(NAME cli.campaign_failures_recorded
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_failures.sh $<TARGET_FILE:afsmc>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-nominal.toml ${CMAKE_CURRENT_BINARY_DIR}/campaign_failures)
add_test(NAME cli.campaign_interrupt
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_interrupt.sh $<TARGET_FILE:afsmc> ${disturbed}
                 ${CMAKE_CURRENT_BINARY_DIR}/campaign_interrupt)
# The actuation table of docs/results.md runs and tabulates its 12 rows (3 servos × 4 laws).
add_test(NAME scripts.actuation
         COMMAND bash -c "bash ${PROJECT_SOURCE_DIR}/scripts/actuation.sh ${CMAKE_CURRENT_BINARY_DIR}/actuation > /dev/null && test $(grep -c '^| ' ${CMAKE_CURRENT_BINARY_DIR}/actuation/actuation.md) -eq 13 && test $(wc -l < ${CMAKE_CURRENT_BINARY_DIR}/actuation/actuation.csv) -eq 13")
# The benchmark table of docs/plants.md runs and tabulates its 18 rows (3 plants × 2 cases × 3 laws).
add_test(NAME scripts.benchmarks
         COMMAND bash -c "bash ${PROJECT_SOURCE_DIR}/scripts/benchmarks.sh ${CMAKE_CURRENT_BINARY_DIR}/benchmarks > /dev/null && test $(grep -c '^| ' ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/benchmarks.md) -eq 19 && test $(wc -l < ${CMAKE_CURRENT_BINARY_DIR}/benchmarks/benchmarks.csv) -eq 19")
# The benchmark sweeps of docs/plants.md run: 3 plants, each grid flown by both laws (grid.csv:
# a header and 2 × 35, 2 × 35, 2 × 20 points), and sweeps.md tabulates them.
add_test(NAME scripts.benchmark_sweeps
         COMMAND bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/benchmark-sweeps && bash ${PROJECT_SOURCE_DIR}/scripts/benchmark-sweeps.sh $d > /dev/null && test $(grep -c '^| ' $d/sweeps.md) -eq 4 && test $(wc -l < $d/ball-beam/grid.csv) -eq 71 && test $(wc -l < $d/cart-pole/grid.csv) -eq 71 && test $(wc -l < $d/tora/grid.csv) -eq 41 && test -s $d/cart-pole/afsmc/envelope.csv")
# The studies of the docs fly hundreds to thousands of runs: in the Release build only (under the
# sanitizers they would take minutes; their code — sweep and its paired statistics, tune,
# campaign — is under the sanitizers in cli.sweep, cli.tune and the study tests).
if(NOT AFSMC_SANITIZE)
  # The REMUS study of docs/results.md runs and tabulates its 16 rows (8 maps × 2 laws) under a
  # header (2 realizations per point here; the docs' table has 20).
  add_test(NAME scripts.remus_study
           COMMAND bash -c "AFSMC_STUDY_REALIZATIONS=2 bash ${PROJECT_SOURCE_DIR}/scripts/remus-study.sh ${CMAKE_CURRENT_BINARY_DIR}/remus-study > /dev/null && test $(grep -c '^| ' ${CMAKE_CURRENT_BINARY_DIR}/remus-study/study.md) -eq 17 && test $(wc -l < ${CMAKE_CURRENT_BINARY_DIR}/remus-study/robust-lag0/grid.csv) -eq 161")
  # The equal-care tuning of docs/plants.md runs: 6 tunings (3 plants × 2 laws), each a summary.
  add_test(NAME scripts.benchmark_tuning
           COMMAND bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/benchmark-tuning && bash ${PROJECT_SOURCE_DIR}/scripts/benchmark-tuning.sh $d > /dev/null && test $(grep -c '^| tuned |' $d/tuning.md) -eq 6 && test -s $d/tora-smc/tuned.toml")
  set_tests_properties(scripts.remus_study scripts.benchmark_tuning PROPERTIES COST 20)
  # The tuned SMCs' reaching check of docs/plants.md: a row per plant, 90 points in reaching.csv.
  add_test(NAME scripts.benchmark_reaching
           COMMAND bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/benchmark-reaching && bash ${PROJECT_SOURCE_DIR}/scripts/benchmark-reaching.sh $d > /dev/null && test $(grep -c '^| [bcT]' $d/reaching.md) -eq 3 && test $(wc -l < $d/reaching.csv) -eq 91")
  # The fair trial of docs/results.md runs: two paired tables (smc and integral_smc against afsmc),
  # 4 metrics each, over 30 pairs.
  add_test(NAME scripts.fair_trial
           COMMAND bash -c "d=${CMAKE_CURRENT_BINARY_DIR}/fair-trial && rm -rf $d && bash ${PROJECT_SOURCE_DIR}/scripts/fair-trial.sh $d > /dev/null && test $(grep -c '^## .* against afsmc (30 pairs' $d/paired.md) -eq 2 && test $(grep -c '^pooled,' $d/paired.csv) -eq 8")
endif()
# The ablation of docs/results.md runs and tabulates its 24 rows (8 forms × 3 cases).
add_test(NAME scripts.ablation
         COMMAND bash -c "bash ${PROJECT_SOURCE_DIR}/scripts/ablation.sh ${CMAKE_CURRENT_BINARY_DIR}/ablation > /dev/null && test $(grep -c '^| ' ${CMAKE_CURRENT_BINARY_DIR}/ablation/ablation.md) -eq 27 && test $(wc -l < ${CMAKE_CURRENT_BINARY_DIR}/ablation/ablation.csv) -eq 25")
add_test(NAME cli.tune
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tune.sh $<TARGET_FILE:afsmc> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/tune)
add_test(NAME cli.sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:afsmc> ${disturbed}
                 ${CMAKE_CURRENT_BINARY_DIR}/sweep)
add_test(NAME cli.compare_realizations
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/compare_realizations.sh $<TARGET_FILE:afsmc> ${disturbed}
                 ${CMAKE_CURRENT_BINARY_DIR}/compare_realizations)
# MPI ranks (Release only: OpenMPI's own allocations trip LeakSanitizer).
if(AFSMC_WITH_MPI AND NOT AFSMC_SANITIZE)
  add_test(NAME cli.campaign_mpi_determinism
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_mpi.sh $<TARGET_FILE:afsmc> ${MPIEXEC_EXECUTABLE}
                   ${disturbed} ${CMAKE_CURRENT_BINARY_DIR}/campaign_mpi)
endif()
# Output folders as one unit; bad inputs refused before anything is written.
add_test(NAME cli.output_folder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/output_folder.sh $<TARGET_FILE:afsmc>
                 ${PROJECT_SOURCE_DIR}/scenarios/paper-disturbed.toml ${CMAKE_CURRENT_BINARY_DIR}/output_folder)
set_tests_properties(cli.output_folder PROPERTIES TIMEOUT 300)
# Nothing lost: foreign folders, the working folder, links and long names refused; own folders
# replaced whole; bad input writes nothing; interrupts leave nothing (issue "Nothing lost").
# Ninety processes that check the file system's state: Release builds only (a minute under the
# sanitizers; cli.output_folder flies the same publishing code there).
if(NOT AFSMC_SANITIZE)
  add_test(NAME cli.nothing_lost
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/nothing_lost.sh $<TARGET_FILE:afsmc>
                   ${PROJECT_SOURCE_DIR}/scenarios/paper-disturbed.toml ${CMAKE_CURRENT_BINARY_DIR}/nothing_lost)
  set_tests_properties(cli.nothing_lost PROPERTIES TIMEOUT 300 COST 50)
endif()
# The study scripts' OUT folders: foreign ones refused, their own replaced whole, nothing left by
# a failed or interrupted study (scripts/lib/study-folder.sh).
add_test(NAME cli.study_folder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_folder.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/study_folder)
# docs/outputs.md lists every column and key the commands write.
add_test(NAME cli.outputs_documented
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outputs_documented.sh $<TARGET_FILE:afsmc>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/outputs_documented)
# Every shell command of the README runs as typed (in the Release build: under the sanitizers
# the 1000-run campaign alone would take minutes).
if(NOT AFSMC_SANITIZE AND AFSMC_BUILD_EXAMPLES)
  add_test(NAME cli.readme_commands
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme_commands)
  set_tests_properties(cli.readme_commands PROPERTIES TIMEOUT 600 COST 100)
endif()

# ctest starts tests in decreasing COST (its measured times once a tree has run them): the long
# ones first, so that a fresh tree's two jobs do not end with one of them alone in a long test.
set_tests_properties(cli.campaign_thread_determinism cli.sweep scripts.ablation
                     scripts.benchmark_sweeps cli.paper cli.tune cli.output_folder PROPERTIES COST 20)

# Margins: the table per channel; a bad option refused naming it (docs/margins.md).
add_test(NAME cli.margins_table
         COMMAND ${expect} 0 "\\| cart \\| [0-9.]+ dB at [0-9.]+ rad/s \\| .* \\| [0-9.]+° at .* \\| 0\\.0[0-9]+ s \\|"
                 $<TARGET_FILE:afsmc> margins cart-pole-flight-ready --record-s 20)
add_test(NAME cli.margins_bad_option
         COMMAND ${expect} 2 "--amplitude 0.9: must be above 0 and at most 0.5"
                 $<TARGET_FILE:afsmc> margins cart-pole-flight-ready --amplitude 0.9)

# The CLI teaches itself: every command's help with examples (the quick ones run), afsmc help
# COMMAND, afsmc schema PREFIX, and the messages that name what would be accepted.
if(NOT AFSMC_SANITIZE)  # flights and figures that check what is printed: Release builds only
  add_test(NAME cli.help_examples
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/help_examples.sh $<TARGET_FILE:afsmc>
                   ${CMAKE_CURRENT_BINARY_DIR}/help_examples)
endif()
add_test(NAME cli.help_of_an_unknown_command
         COMMAND ${expect} 2 "afsmc help rn: 'rn' is not a command; did you mean 'run'\\?"
                 $<TARGET_FILE:afsmc> help rn)
add_test(NAME cli.schema_prefix
         COMMAND ${expect} 0 "^  cart\\.smc\\.delta  number"
                 $<TARGET_FILE:afsmc> schema cart.smc)
add_test(NAME cli.schema_prefix_unknown
         COMMAND ${expect} 2 "no key starts with 'dpth.afsmc'; did you mean 'depth.afsmc'\\?"
                 $<TARGET_FILE:afsmc> schema dpth.afsmc)
add_test(NAME cli.a_fin_limit_in_radians_is_refused
         COMMAND ${expect} 2 "vehicle.fin_limit_deg: is below 1°: a limit given in radians\\? Give it in degrees"
                 $<TARGET_FILE:afsmc> check paper-nominal --set vehicle.fin_limit_deg=0.237)
add_test(NAME cli.paper_takes_no_set
         COMMAND ${expect} 2 "the paper's cases fly as written and take no --set; run or compare a case with it instead"
                 $<TARGET_FILE:afsmc> paper --set depth.k1=1)

# The shipped scenarios by name: listed by `afsmc scenarios`, taken by a bare name from any folder.
add_test(NAME cli.scenarios_lists_the_shipped
         COMMAND ${expect} 0 "flight-ready +remus100 +A flight-ready loop" $<TARGET_FILE:afsmc> scenarios)
add_test(NAME cli.a_bare_name_is_a_shipped_scenario
         COMMAND ${expect} 0 "name = \"cart-pole-flight-ready\"" $<TARGET_FILE:afsmc> check cart-pole-flight-ready)
add_test(NAME cli.an_unknown_bare_name_points_at_the_list
         COMMAND ${expect} 2 "nosuch: no such scenario file here, and no shipped scenario of that name \\(`afsmc scenarios`"
                 $<TARGET_FILE:afsmc> run nosuch)
