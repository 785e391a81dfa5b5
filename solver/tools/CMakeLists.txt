# Thin gflags mains: parse flags, call the library.
add_executable(dirtrel_solve dirtrel_solve.cc)
target_link_libraries(dirtrel_solve PRIVATE dirtrel_solver gflags)
dirtrel_set_warnings(dirtrel_solve)

# Measurements behind the docs/benchmarks.md tables (scripts/benchmark_dirtrel.py).
# The linear-algebra floor (factorisation_cost.h), a library of its own for its test.
add_library(dirtrel_factorisation_cost STATIC factorisation_cost.cc)
target_include_directories(dirtrel_factorisation_cost PRIVATE ${DIRTREL_CHOLMOD_INCLUDE_DIR})
target_link_libraries(dirtrel_factorisation_cost PUBLIC dirtrel_solver
                      PRIVATE ${DIRTREL_CHOLMOD_LIBRARY})
dirtrel_set_warnings(dirtrel_factorisation_cost)
add_executable(dirtrel_benchmark dirtrel_benchmark.cc sweep_benchmark.cc nlp_benchmark.cc)
target_link_libraries(dirtrel_benchmark PRIVATE dirtrel_factorisation_cost gflags)
# IPOPT as a peer in --mode=nlp, when Debian's coinor-libipopt-dev is installed (ipopt_peer.h).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(DIRTREL_IPOPT QUIET ipopt)
endif()
if(DIRTREL_IPOPT_FOUND)
  target_sources(dirtrel_benchmark PRIVATE ipopt_peer.cc)
  target_compile_definitions(dirtrel_benchmark PRIVATE DIRTREL_HAVE_IPOPT ${DIRTREL_IPOPT_CFLAGS_OTHER})
  target_include_directories(dirtrel_benchmark PRIVATE ${DIRTREL_IPOPT_INCLUDE_DIRS})
  target_link_libraries(dirtrel_benchmark PRIVATE ${DIRTREL_IPOPT_LINK_LIBRARIES})
  message(STATUS "dirtrel_benchmark: IPOPT found, --mode=nlp runs it as a peer")
endif()
dirtrel_set_warnings(dirtrel_benchmark)

# Closed-loop simulation of a solution on the true plant (sweeps, funnel samples, plots).
add_executable(dirtrel_simulate dirtrel_simulate.cc)
target_link_libraries(dirtrel_simulate PRIVATE dirtrel_solver gflags)
dirtrel_set_warnings(dirtrel_simulate)

# Checks a robot plugin's derivatives before the solver uses it (the test suite's check,
# dirtrel/plugin_check.h). Needs the loader and the check only, not Ceres.
add_executable(dirtrel_check_plugin dirtrel_check_plugin.cc)
target_link_libraries(dirtrel_check_plugin PRIVATE dirtrel_plugins dirtrel_plugin_check gflags)
dirtrel_set_warnings(dirtrel_check_plugin)

# The installed programs (dirtrel_benchmark is a development tool and stays in the build tree).
# The loader finds plugins in <bin>/../lib/dirtrel/robots, in the build tree and installed.
install(TARGETS dirtrel_solve dirtrel_simulate dirtrel_check_plugin
        EXPORT dirtrelTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
