# One plugin per robot. A robot added here is picked up by the plugin derivative test
# (tests/plugin_derivatives_test.cc) without new test code.
dirtrel_add_robot_plugin(NAME pendulum SOURCES pendulum/pendulum.cc)
dirtrel_add_robot_plugin(NAME cartpole SOURCES cartpole/cartpole.cc)
dirtrel_add_robot_plugin(NAME linear SOURCES linear/linear.cc)
dirtrel_add_robot_plugin(NAME quadrotor SOURCES quadrotor/quadrotor.cc)
add_subdirectory(urdf)
