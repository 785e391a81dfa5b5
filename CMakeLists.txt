cmake_minimum_required(VERSION 3.16)
project(dirtrel VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The build tree mirrors an installation: bin/ for programs, lib/dirtrel/robots/ for robot
# plugins. The solver looks for plugins in <its directory>/../lib/dirtrel/robots in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(DIRTREL_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/dirtrel/robots)

# Installed layout (cmake --install build --prefix P): P/bin/ programs, P/lib/dirtrel/robots/
# plugins (always "lib": the loader looks in <bin>/../lib/dirtrel/robots), P/include/dirtrel/
# the plugin ABI and SDK headers, P/<libdir>/cmake/dirtrel/ the package config for
# find_package(dirtrel), P/share/dirtrel/problems/ the example problem files.
include(GNUInstallDirs)
set(DIRTREL_ROBOT_INSTALL_DIR lib/dirtrel/robots)
set(DIRTREL_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dirtrel)

find_package(Ceres 2.1 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(Threads REQUIRED)
# CHOLMOD (SuiteSparse, which Ceres is built with): the projected LM's supernodal Cholesky.
find_path(DIRTREL_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(DIRTREL_CHOLMOD_LIBRARY cholmod)
if(NOT DIRTREL_CHOLMOD_INCLUDE_DIR OR NOT DIRTREL_CHOLMOD_LIBRARY)
  message(FATAL_ERROR "CHOLMOD (cholmod.h, libcholmod) not found: install libsuitesparse-dev "
                      "(scripts/setup.sh does), or set DIRTREL_CHOLMOD_INCLUDE_DIR and "
                      "DIRTREL_CHOLMOD_LIBRARY")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DirtrelWarnings)
include(DirtrelPlugin)

add_subdirectory(plugins)
add_subdirectory(robots)
add_subdirectory(solver)

# The package config: dirtrel::plugin_sdk (exported by plugins/), the programs as imported
# executables dirtrel::dirtrel_solve and dirtrel::dirtrel_check_plugin (solver/tools/), and
# dirtrel_add_robot_plugin() (cmake/DirtrelPlugin.cmake). See docs/robot_plugins.md.
include(CMakePackageConfigHelpers)
# The robot ABI version, for the config (plugins/include/dirtrel/robot_model.h is the source).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/include/dirtrel/robot_model.h
     DIRTREL_ABI_LINE REGEX "constexpr int kRobotAbiVersion = [0-9]+")
if(NOT DIRTREL_ABI_LINE MATCHES "kRobotAbiVersion = ([0-9]+)")
  message(FATAL_ERROR "no 'constexpr int kRobotAbiVersion = N;' in robot_model.h")
endif()
set(DIRTREL_ROBOT_ABI_VERSION ${CMAKE_MATCH_1})
# Where this build found ceres/jet.h: a hint for the config, which looks for the header only.
get_target_property(DIRTREL_CERES_INCLUDE_HINT Ceres::ceres INTERFACE_INCLUDE_DIRECTORIES)
configure_package_config_file(cmake/dirtrelConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/dirtrelConfig.cmake
  INSTALL_DESTINATION ${DIRTREL_CMAKE_INSTALL_DIR}
  PATH_VARS DIRTREL_ROBOT_INSTALL_DIR CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR)
# 0.x: a new minor version may change the SDK.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dirtrelConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dirtrelConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/dirtrelConfigVersion.cmake
              cmake/DirtrelPlugin.cmake
        DESTINATION ${DIRTREL_CMAKE_INSTALL_DIR})
install(EXPORT dirtrelTargets NAMESPACE dirtrel:: DESTINATION ${DIRTREL_CMAKE_INSTALL_DIR})
install(DIRECTORY data/problems DESTINATION ${CMAKE_INSTALL_DATADIR}/dirtrel
        FILES_MATCHING PATTERN "*.yaml")

# What a user needs to solve and simulate: the programs and every robot plugin, without the test
# suite (scripts/solve_default.sh builds this target).
add_custom_target(dirtrel_programs)
add_dependencies(dirtrel_programs dirtrel_solve dirtrel_simulate dirtrel_check_plugin)
get_property(DIRTREL_ROBOT_TARGETS GLOBAL PROPERTY DIRTREL_ROBOT_TARGETS)
if(DIRTREL_ROBOT_TARGETS)
  add_dependencies(dirtrel_programs ${DIRTREL_ROBOT_TARGETS})
endif()

option(DIRTREL_BUILD_TESTS "Build the test suite" ON)
if(DIRTREL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# libFuzzer targets (tests/fuzz/): a build directory of its own, configured with clang++
# (scripts/fuzz.sh builds and runs them).
option(DIRTREL_BUILD_FUZZERS "Build the libFuzzer targets (needs clang++)" OFF)
if(DIRTREL_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
