# The URDF robot's rigid-body chain library: dynamics templated on the scalar (see
# rigid_body_dynamics.h). The URDF parser and the plugin `urdf` follow.
add_library(dirtrel_urdf STATIC chain_model.cc)
target_include_directories(dirtrel_urdf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dirtrel_urdf PUBLIC dirtrel_plugin_sdk Eigen3::Eigen)
set_target_properties(dirtrel_urdf PROPERTIES POSITION_INDEPENDENT_CODE ON)
dirtrel_set_warnings(dirtrel_urdf)
