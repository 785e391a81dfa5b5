# The solver library: everything below tools/. Each folder is one stage of a solve
# (docs/design.md: solve).
file(GLOB DIRTREL_SOLVER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/dynamics/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/residuals/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/constraints/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/transcription/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/optimizer/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/reduced/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/lqr/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/linalg/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/simulation/*.cc)
add_library(dirtrel_solver STATIC ${DIRTREL_SOLVER_SOURCES})
target_include_directories(dirtrel_solver PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(dirtrel_solver PUBLIC dirtrel_plugins dirtrel_plugin_sdk Ceres::ceres
                                            Eigen3::Eigen yaml-cpp Threads::Threads)
target_include_directories(dirtrel_solver PRIVATE ${DIRTREL_CHOLMOD_INCLUDE_DIR})
target_link_libraries(dirtrel_solver PRIVATE ${DIRTREL_CHOLMOD_LIBRARY})
# A stalled solve checks the plugin's derivatives at its iterate (stall_derivative_check.h).
target_link_libraries(dirtrel_solver PRIVATE dirtrel_plugin_check)
dirtrel_set_warnings(dirtrel_solver)
# The headers nearly every source includes, parsed once (compile time).
target_precompile_headers(dirtrel_solver PRIVATE <Eigen/Dense> <Eigen/Sparse> <ceres/jet.h>
                          <ceres/cost_function.h> <ceres/problem.h> <memory> <string> <vector>)

add_subdirectory(tools)
