# libFuzzer targets for the three readers of user input (docs/testing.md, "Fuzzing"):
#
#   fuzz_problem_file    problem-file text -> ParseProblemYaml -> PrepareProblem (robot loaded,
#                        parameters applied, defaults filled, validated) -> LinearInitialGuess
#   fuzz_solution_json   solution.json text -> ParseSolutionJson -> CheckSolutionNumbers (both
#                        uses) -> GuessFromSolution, ClosedLoopSimulator; and the round trip
#                        SolutionToJson -> ParseSolutionJson -> SolutionToJson must be exact
#   fuzz_simulate_flags  dirtrel_simulate's flags as name=value lines -> ParseSimulateFlags ->
#                        the sweep's values and the disturbance signal
#
# Enabled by -DDIRTREL_BUILD_FUZZERS=ON with clang++ in a build directory of its own
# (scripts/fuzz.sh). The input layer's sources are compiled here once more with coverage
# instrumentation, AddressSanitizer and UndefinedBehaviorSanitizer (every UBSan report aborts,
# so that libFuzzer counts it); the rest of the solver is not built. Every error a target
# expects is the project's InputError or PluginError; anything else that escapes (another
# exception, a crash, a leak, more than -rss_limit_mb of memory) is a finding.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DIRTREL_BUILD_FUZZERS needs clang++ (libFuzzer): configure a build "
                      "directory of its own with -DCMAKE_CXX_COMPILER=clang++ (scripts/fuzz.sh)")
endif()

set(DIRTREL_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
                            -fno-omit-frame-pointer)

# What the three readers run, and nothing else: the solver's transcription and optimiser stay
# out, so that building the targets takes a minute.
set(DIRTREL_FUZZ_INPUT_SOURCES
  ${PROJECT_SOURCE_DIR}/plugins/elf_symbol_probe.cc
  ${PROJECT_SOURCE_DIR}/plugins/loader.cc
  ${PROJECT_SOURCE_DIR}/solver/io/atomic_file.cc
  ${PROJECT_SOURCE_DIR}/solver/io/bounded_file.cc
  ${PROJECT_SOURCE_DIR}/solver/io/json_writer.cc
  ${PROJECT_SOURCE_DIR}/solver/io/parse_number.cc
  ${PROJECT_SOURCE_DIR}/solver/io/problem_file.cc
  ${PROJECT_SOURCE_DIR}/solver/io/solution_check.cc
  ${PROJECT_SOURCE_DIR}/solver/io/solution_json.cc
  ${PROJECT_SOURCE_DIR}/solver/prepare_problem.cc
  ${PROJECT_SOURCE_DIR}/solver/problem_defaults.cc
  ${PROJECT_SOURCE_DIR}/solver/problem_names.cc
  ${PROJECT_SOURCE_DIR}/solver/problem_validation.cc
  ${PROJECT_SOURCE_DIR}/solver/simulation/closed_loop_simulator.cc
  ${PROJECT_SOURCE_DIR}/solver/simulation/disturbance_signal.cc
  ${PROJECT_SOURCE_DIR}/solver/simulation/disturbance_spec.cc
  ${PROJECT_SOURCE_DIR}/solver/simulation/parameter_sweep.cc
  ${PROJECT_SOURCE_DIR}/solver/simulation/plant_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/simulation/sample_spec.cc
  ${PROJECT_SOURCE_DIR}/solver/simulation/simulate_flags.cc
  ${PROJECT_SOURCE_DIR}/solver/transcription/initial_guess.cc)
add_library(dirtrel_fuzz_inputs STATIC ${DIRTREL_FUZZ_INPUT_SOURCES})
target_include_directories(dirtrel_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/plugins/include)
target_link_libraries(dirtrel_fuzz_inputs PUBLIC dirtrel_plugin_sdk Eigen3::Eigen yaml-cpp
                                                 Boost::filesystem ${CMAKE_DL_LIBS})
# -UNDEBUG: assert() and Eigen's index and size checks stay on, each a finding when it fires;
# -O1 -gline-tables-only: libFuzzer's usual trade between speed and readable stack traces.
target_compile_options(dirtrel_fuzz_inputs PUBLIC ${DIRTREL_FUZZ_SANITIZERS} -UNDEBUG -O1
                                                  -gline-tables-only
                                           PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(dirtrel_fuzz_inputs PUBLIC -fsanitize=address,undefined)
dirtrel_set_warnings(dirtrel_fuzz_inputs)

# The robots the problem-file target loads by name; the urdf robot (a model file of its own)
# is left out, so a problem for it ends in the loader's PluginError.
set(DIRTREL_FUZZ_ROBOTS dirtrel_robot_pendulum dirtrel_robot_cartpole dirtrel_robot_linear
                        dirtrel_robot_quadrotor)

add_custom_target(dirtrel_fuzzers)
foreach(name problem_file solution_json simulate_flags)
  add_executable(fuzz_${name} ${name}_fuzzer.cc)
  target_link_libraries(fuzz_${name} PRIVATE dirtrel_fuzz_inputs)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    DIRTREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DIRTREL_PLUGIN_DIR="${DIRTREL_PLUGIN_OUTPUT_DIRECTORY}")
  dirtrel_set_warnings(fuzz_${name})
  add_dependencies(fuzz_${name} ${DIRTREL_FUZZ_ROBOTS})
  add_dependencies(dirtrel_fuzzers fuzz_${name})
endforeach()
