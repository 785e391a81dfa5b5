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

# Installed: the SDK target (as dirtrel::plugin_sdk, with the headers in <prefix>/include; the
# package config adds the directory of ceres/jet.h) and the public headers, including the
# derivative check that dirtrel_check_plugin runs, for a plugin author's own tests. The loader
# stays inside the solver.
set_target_properties(dirtrel_plugin_sdk PROPERTIES EXPORT_NAME plugin_sdk)
install(TARGETS dirtrel_plugin_sdk EXPORT dirtrelTargets
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/dirtrel/robot_model.h include/dirtrel/robot_configuration.h
              include/dirtrel/plugin_exports.h
              include/dirtrel/sdk.h include/dirtrel/constant.h plugin_check.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dirtrel)
