<?xml version="1.0"?>
<!-- A two-link arm in the x-z plane, both joints turning about y, q = [0, 0] hanging straight
     down. The parameters are those of the acrobot plugin (robots/acrobot), Drake's acrobot:
     link 1 of 1 kg, 1 m, centre of mass 0.5 m from the shoulder, inertia 0.083 kg m^2 about it;
     link 2 of 1 kg, 2 m, centre of mass 1 m from the elbow, inertia 0.33 kg m^2 about it;
     damping 0.1 N m s at both joints. Unlike the acrobot both joints are actuated (effort limit
     20 N m each).
     Use: robot: {plugin: urdf, file: ../robots/two_link.urdf, disturbance_frame: tip} -->
<robot name="two_link">
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="20" velocity="20"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.083" ixy="0" ixz="0" iyy="0.083" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 -1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.2832" upper="6.2832" effort="20" velocity="20"/>
    <dynamics damping="0.1"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0 0 -1" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.33" ixy="0" ixz="0" iyy="0.33" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <!-- The end of link 2: a frame for the disturbance force (and a payload, 0 kg here). -->
  <joint name="forearm_to_tip" type="fixed">
    <parent link="forearm"/>
    <child link="tip"/>
    <origin xyz="0 0 -2" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
