# The plugin boundary: the header-only SDK (for plugins) and the loader (for the host).

# Header-only: the ABI, the export macro and the Jet SDK. Ceres contributes jet.h only.
add_library(dirtrel_plugin_sdk INTERFACE)
target_include_directories(dirtrel_plugin_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:$<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>>)
target_link_libraries(dirtrel_plugin_sdk INTERFACE Eigen3::Eigen Boost::headers)
target_compile_features(dirtrel_plugin_sdk INTERFACE cxx_std_17)

# The loader (host side): Boost.DLL on Boost.Filesystem.
add_library(dirtrel_plugins STATIC loader.cc elf_symbol_probe.cc)
target_include_directories(dirtrel_plugins PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dirtrel_plugins PUBLIC Boost::filesystem Boost::headers ${CMAKE_DL_LIBS})
dirtrel_set_warnings(dirtrel_plugins)

# The derivative check of a robot plugin (include/dirtrel/plugin_check.h): the test suite,
# dirtrel_check_plugin and a plugin author's own tests run it. Needs the ABI header only.
add_library(dirtrel_plugin_check STATIC plugin_check.cc)
target_link_libraries(dirtrel_plugin_check PUBLIC dirtrel_plugin_sdk)
target_include_directories(dirtrel_plugin_check PRIVATE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
dirtrel_set_warnings(dirtrel_plugin_check)

# Installed: the SDK target (as dirtrel::plugin_sdk, with the headers in <prefix>/include; the
# package config adds the directory of ceres/jet.h), the derivative check (as
# dirtrel::plugin_check, a static library) and the public headers. The loader stays inside the
# solver.
set_target_properties(dirtrel_plugin_sdk PROPERTIES EXPORT_NAME plugin_sdk)
set_target_properties(dirtrel_plugin_check PROPERTIES EXPORT_NAME plugin_check)
install(TARGETS dirtrel_plugin_sdk dirtrel_plugin_check EXPORT dirtrelTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/dirtrel/robot_model.h include/dirtrel/robot_configuration.h
              include/dirtrel/robot_outputs.h
              include/dirtrel/plugin_exports.h include/dirtrel/sdk.h include/dirtrel/constant.h
              include/dirtrel/plugin_check.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dirtrel)
