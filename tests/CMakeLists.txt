# Each tests/<name>_test.cc is one GoogleTest executable; every test in it becomes a ctest test.
find_package(GTest REQUIRED)
include(GoogleTest)

# Plugins used only by the tests: a library without the factory, one with a wrong ABI
# version, one with a deliberately wrong derivative. They are built next to the tests, not on
# the default plugin path.
set(DIRTREL_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
file(GLOB DIRTREL_TEST_PLUGINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/*.cc)
foreach(src ${DIRTREL_TEST_PLUGINS})
  get_filename_component(name ${src} NAME_WE)
  dirtrel_add_robot_plugin(NAME ${name} SOURCES ${src} OUTPUT_DIRECTORY ${DIRTREL_TEST_PLUGIN_DIR})
  target_include_directories(dirtrel_robot_${name} PRIVATE ${PROJECT_SOURCE_DIR})  # shared models
endforeach()

add_library(dirtrel_test_support INTERFACE)
target_include_directories(dirtrel_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(dirtrel_test_support INTERFACE
  DIRTREL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DIRTREL_BINARY_DIR="${CMAKE_BINARY_DIR}"
  DIRTREL_PLUGIN_DIR="${DIRTREL_PLUGIN_OUTPUT_DIRECTORY}"
  DIRTREL_TEST_PLUGIN_DIR="${DIRTREL_TEST_PLUGIN_DIR}")

file(GLOB DIRTREL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
set(DIRTREL_TEST_PCH "")  # the first test's precompiled headers, shared by the others
foreach(src ${DIRTREL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE dirtrel_solver dirtrel_test_support GTest::gtest_main)
  dirtrel_set_warnings(${name})
  # The headers nearly every test includes, parsed once for all of them (compile time).
  if(DIRTREL_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM ${DIRTREL_TEST_PCH})
  else()
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <Eigen/Dense> <memory> <string>
                              <vector>)
    set(DIRTREL_TEST_PCH ${name})
  endif()
  # Tests need the plugins (and the programs, for command-line tests) to be built.
  add_dependencies(${name} dirtrel_robot_pendulum dirtrel_robot_cartpole dirtrel_robot_linear
                           dirtrel_robot_quadrotor dirtrel_robot_urdf
                           dirtrel_solve dirtrel_simulate)
  foreach(p ${DIRTREL_TEST_PLUGINS})
    get_filename_component(pname ${p} NAME_WE)
    add_dependencies(${name} dirtrel_robot_${pname})
  endforeach()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()

# Robot plugins as a product (docs/robot_plugins.md): dirtrel_check_plugin is a program under
# test; the install test installs this build into a temporary prefix, builds robots/acrobot out
# of tree against it, checks the plugin and solves its swing-up.
add_dependencies(check_plugin_test dirtrel_check_plugin)
target_link_libraries(plugin_derivatives_test PRIVATE dirtrel_plugin_check)
target_link_libraries(urdf_plugin_test PRIVATE dirtrel_plugin_check)
target_link_libraries(factorisation_cost_test PRIVATE dirtrel_factorisation_cost)
add_test(NAME install_out_of_tree_acrobot
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_COMMAND} ${CMAKE_CTEST_COMMAND})
set_tests_properties(install_out_of_tree_acrobot PROPERTIES LABELS install TIMEOUT 300)

# The input-limit tests run dirtrel_simulate and dirtrel_benchmark too.
add_dependencies(input_limits_test dirtrel_simulate dirtrel_benchmark)

# The ELF probe test puts a copy of libgflags on a plugin path: a foreign library whose static
# initialisers end a program that has gflags already.
find_library(DIRTREL_FOREIGN_LIBRARY NAMES gflags REQUIRED)
target_compile_definitions(elf_symbol_probe_test PRIVATE
  DIRTREL_FOREIGN_LIBRARY="${DIRTREL_FOREIGN_LIBRARY}")
add_dependencies(output_directory_test dirtrel_simulate)

# The repository stands alone: documentation links and cited docs/ paths exist, nothing cites
# material outside it (scripts/check_links.py).
add_test(NAME docs_links COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check_links.py
         ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_links PROPERTIES LABELS docs)

# The URDF robot's chain library (robots/urdf/).
target_link_libraries(rigid_body_dynamics_test PRIVATE dirtrel_urdf)
target_link_libraries(urdf_robot_test PRIVATE dirtrel_urdf)
add_dependencies(urdf_plugin_test dirtrel_robot_urdf)
