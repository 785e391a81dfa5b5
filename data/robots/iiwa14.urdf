<?xml version="1.0"?>
<!-- KUKA LBR iiwa 14 R820, the model of the paper-era arm example: seven revolute joints, each
     about its frame's z axis, effort limit 300 N m and viscous damping 0.5 N m s per joint, and
     a 4 kg payload ("weight_link", a container carried by the arm) 0.011 m beyond the flange.
     Kinematic and inertial parameters from the public iiwa 14 descriptions of that time (the
     ones with products of inertia iyz); total mass 34.61 kg with the payload. At q = 0 the arm
     points straight up: joints at z = 0.1575, 0.36, 0.5645, 0.78, 0.9645, 1.18, 1.261 m, the
     flange at 1.306 m.
     Use: robot: {plugin: urdf, file: ../robots/iiwa14.urdf, disturbance_frame: weight_link}
     (payload_link defaults to the disturbance frame: payload_mass is the container's mass). -->
<robot name="iiwa14">
  <link name="base"/>
  <joint name="base_joint" type="fixed">
    <parent link="base"/>
    <child link="iiwa_link_0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="iiwa_link_0">
    <inertial>
      <origin xyz="-0.1 0 0.07" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="300" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_1">
    <inertial>
      <origin xyz="0 -0.03 0.12" rpy="0 0 0"/>
      <mass value="5.76"/>
      <inertia ixx="0.033" ixy="0" ixz="0" iyy="0.0333" iyz="0.004887" izz="0.0123"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.2025" rpy="1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="300" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_2">
    <inertial>
      <origin xyz="0.0003 0.059 0.042" rpy="0 0 0"/>
      <mass value="6.35"/>
      <inertia ixx="0.0305" ixy="0" ixz="0" iyy="0.0304" iyz="0.004887" izz="0.011"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0.2045 0" rpy="1.57079632679 0 3.14159265359"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="300" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_3">
    <inertial>
      <origin xyz="0 0.03 0.13" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0.00487" izz="0.0076"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.2155" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="300" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_4">
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.0164" iyz="0.00284" izz="0.006"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0.1845 0" rpy="-1.57079632679 3.14159265359 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96705972839" upper="2.96705972839" effort="300" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_5">
    <inertial>
      <origin xyz="0.0001 0.021 0.076" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0.00309" izz="0.00449"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.2155" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.09439510239" upper="2.09439510239" effort="300" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_6">
    <inertial>
      <origin xyz="0 0.0006 0.0004" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0047" iyz="0.000246" izz="0.0036"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.57079632679 3.14159265359 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05432619099" upper="3.05432619099" effort="300" velocity="10"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="iiwa_link_7">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee_kuka"/>
    <origin xyz="0 0 0.045" rpy="3.14159265359 3.14159265359 3.14159265359"/>
  </joint>
  <link name="iiwa_link_ee_kuka"/>
  <joint name="tool0_joint" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.045" rpy="0 -1.57079632679 0"/>
  </joint>
  <link name="iiwa_link_ee"/>
  <joint name="ee_grasp_joint" type="fixed">
    <parent link="iiwa_link_ee_kuka"/>
    <child link="weight_link"/>
    <origin xyz="0 0 0.011" rpy="0 0 0"/>
  </joint>
  <link name="weight_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4"/>
      <inertia ixx="0.027" ixy="0" ixz="0" iyy="0.027" iyz="0" izz="0.027"/>
    </inertial>
  </link>
</robot>
