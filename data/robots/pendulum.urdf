<?xml version="1.0"?>
<!-- A one-link pendulum: a point mass of 1 kg 0.5 m below a pivot that turns about y, viscous
     damping 0.1 N m s, torque limit 3 N m. The robot of the pendulum plugin (robots/pendulum)
     with its default parameters; q = 0 hangs down.
     Use: robot: {plugin: urdf, file: ../robots/pendulum.urdf, disturbance_frame: bob}
     (payload_link defaults to the disturbance frame, so payload_mass is the pendulum's mass). -->
<robot name="pendulum">
  <link name="base"/>
  <joint name="pivot" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="3" velocity="20"/>
    <dynamics damping="0.1"/>
  </joint>
  <!-- A massless rod; the mass is the fixed link "bob" at its end. -->
  <link name="arm"/>
  <joint name="arm_to_bob" type="fixed">
    <parent link="arm"/>
    <child link="bob"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
