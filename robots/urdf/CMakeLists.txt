# The URDF robot: a rigid-body chain library (dynamics templated on the scalar, the URDF parser,
# the RobotModel) and the plugin `urdf` built on it. See docs/robot_plugins.md, "Bringing your
# own URDF". liburdfdom parses the XML (scripts/setup.sh installs liburdfdom-dev).
find_package(urdfdom REQUIRED)

add_library(dirtrel_urdf STATIC chain_model.cc urdf_chain_parser.cc urdf_robot.cc)
target_include_directories(dirtrel_urdf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dirtrel_urdf PUBLIC dirtrel_plugin_sdk Eigen3::Eigen
                      PRIVATE urdfdom::urdfdom_model)
set_target_properties(dirtrel_urdf PROPERTIES POSITION_INDEPENDENT_CODE ON
                                              CXX_VISIBILITY_PRESET hidden
                                              VISIBILITY_INLINES_HIDDEN ON)
dirtrel_set_warnings(dirtrel_urdf)

# The bare plugin's model: data/robots/two_link.urdf compiled in (default_model.h.in).
set(DIRTREL_DEFAULT_URDF_FILE ${PROJECT_SOURCE_DIR}/data/robots/two_link.urdf)
file(READ ${DIRTREL_DEFAULT_URDF_FILE} DIRTREL_DEFAULT_URDF)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DIRTREL_DEFAULT_URDF_FILE})
configure_file(default_model.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/robots/urdf/default_model.h
               @ONLY)

dirtrel_add_robot_plugin(NAME urdf SOURCES urdf_plugin.cc)
target_include_directories(dirtrel_robot_urdf PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(dirtrel_robot_urdf PRIVATE dirtrel_urdf)
dirtrel_set_warnings(dirtrel_robot_urdf)
