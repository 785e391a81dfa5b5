# dirtrel_add_robot_plugin(NAME <name> SOURCES <files...>
#                          [OUTPUT_DIRECTORY <dir>]
#                          [INSTALL_DESTINATION <dir> | NO_INSTALL])
#
# Builds the robot plugin dirtrel_robot_<name>.so (target dirtrel_robot_<name>): a MODULE
# library with hidden visibility that exports only the two entry points of the plugin ABI
# (dirtrel/robot_model.h). It needs the headers of the SDK, Ceres (jet.h only), Eigen and Boost,
# and links none of their libraries: never link Ceres::ceres into a plugin.
#
# The same function works in this source tree and downstream:
#
#   find_package(dirtrel REQUIRED)                        # <prefix>/lib/cmake/dirtrel
#   dirtrel_add_robot_plugin(NAME acrobot SOURCES acrobot.cc)
#
# In this source tree the SDK is the target dirtrel_plugin_sdk; a downstream project gets it as
# dirtrel::plugin_sdk from find_package(dirtrel), which also includes this file.
#
# Flags: C++17, -fvisibility=hidden -fvisibility-inlines-hidden (the ABI class is
# BOOST_SYMBOL_VISIBLE, so its type information still matches the solver's), and
# -Wl,--no-undefined, so that a symbol the plugin uses but does not define (say, a function of
# the Ceres library) fails the link here instead of the dlopen() in the solver.
#
# OUTPUT_DIRECTORY: where the .so is built. Default: in this tree the solver's plugin directory
# (build/lib/dirtrel/robots); downstream CMAKE_LIBRARY_OUTPUT_DIRECTORY, else the current
# binary directory.
#
# Installation: `cmake --install` puts the plugin in INSTALL_DESTINATION, by default
# lib/dirtrel/robots (DIRTREL_ROBOT_INSTALL_DIR), where a dirtrel_solve installed in the same
# prefix finds it by name. NO_INSTALL, or an OUTPUT_DIRECTORY without INSTALL_DESTINATION (the
# test plugins of this tree), installs nothing.
#
# Plugins must be built with the same compiler and standard library as the solver
# (std::string and std::vector cross the plugin boundary): downstream, another compiler or
# major version than the one dirtrel was built with gives a warning.
if(NOT DEFINED DIRTREL_ROBOT_INSTALL_DIR)
  set(DIRTREL_ROBOT_INSTALL_DIR lib/dirtrel/robots)
endif()

function(dirtrel_add_robot_plugin)
  cmake_parse_arguments(ARG "NO_INSTALL" "NAME;OUTPUT_DIRECTORY;INSTALL_DESTINATION" "SOURCES"
                        ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "dirtrel_add_robot_plugin: give NAME <name> and SOURCES <files...>")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "dirtrel_add_robot_plugin(${ARG_NAME}): unknown arguments "
                        "'${ARG_UNPARSED_ARGUMENTS}'. Known: NAME, SOURCES, OUTPUT_DIRECTORY, "
                        "INSTALL_DESTINATION, NO_INSTALL.")
  endif()
  if(NOT ARG_NAME MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "dirtrel_add_robot_plugin: NAME '${ARG_NAME}' must be a lowercase "
                        "identifier (letters, digits, _): problem files refer to robots by it")
  endif()
  set(target dirtrel_robot_${ARG_NAME})
  add_library(${target} MODULE ${ARG_SOURCES})
  # Collected for the dirtrel_programs target of this source tree (harmless downstream).
  set_property(GLOBAL APPEND PROPERTY DIRTREL_ROBOT_TARGETS ${target})
  if(TARGET dirtrel_plugin_sdk)
    target_link_libraries(${target} PRIVATE dirtrel_plugin_sdk)
  elseif(TARGET dirtrel::plugin_sdk)
    target_link_libraries(${target} PRIVATE dirtrel::plugin_sdk)
  else()
    message(FATAL_ERROR "dirtrel_add_robot_plugin: no dirtrel SDK target. Call "
                        "find_package(dirtrel REQUIRED) before dirtrel_add_robot_plugin().")
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    SUFFIX ".so"
    OUTPUT_NAME ${target}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF
    POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    target_link_options(${target} PRIVATE "LINKER:--no-undefined")
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED DIRTREL_PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY ${DIRTREL_PLUGIN_OUTPUT_DIRECTORY})
  endif()

  set(destination "")
  if(ARG_INSTALL_DESTINATION)
    set(destination ${ARG_INSTALL_DESTINATION})
  elseif(NOT ARG_NO_INSTALL AND NOT ARG_OUTPUT_DIRECTORY)
    set(destination ${DIRTREL_ROBOT_INSTALL_DIR})
  endif()
  if(destination AND NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${destination})
  endif()

  if(DEFINED dirtrel_CXX_COMPILER_ID AND NOT TARGET dirtrel_plugin_sdk)
    string(REGEX MATCH "^[0-9]+" major "${CMAKE_CXX_COMPILER_VERSION}")
    string(REGEX MATCH "^[0-9]+" dirtrel_major "${dirtrel_CXX_COMPILER_VERSION}")
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL dirtrel_CXX_COMPILER_ID OR
       NOT major STREQUAL dirtrel_major)
      message(WARNING "dirtrel_add_robot_plugin(${ARG_NAME}): dirtrel was built with "
                      "${dirtrel_CXX_COMPILER_ID} ${dirtrel_CXX_COMPILER_VERSION}, this project "
                      "uses ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}. std::string "
                      "and std::vector cross the plugin boundary, so both must use the same C++ "
                      "standard library (and string ABI). If the solver then fails to load the "
                      "plugin or crashes in it, build it with ${dirtrel_CXX_COMPILER_ID} "
                      "${dirtrel_CXX_COMPILER_VERSION}.")
    endif()
  endif()
endfunction()
