<?xml version="1.0"?>
<!-- The names of published descriptions that are no identifiers (tests/urdf_import_test.cpp):
     ROS-Industrial's frame link named `base` below the root (every UR description), a
     simulator's `__` prefix in a joint name, and two joint names that map alike
     (wrist-1 and wrist.1 both give wrist_1). -->
<robot name="ur__like">
  <link name="base_link"/>
  <link name="base"/>
  <joint name="base_link-base_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0.0123 -0.0071 0.0437" rpy="0 0 0"/>
      <mass value="3.7000"/>
      <inertia ixx="0.010267495893" ixy="0.000013" ixz="-0.0000417" iyy="0.010267495893" iyz="0.0000211" izz="0.00666"/>
    </inertial>
  </link>
  <joint name="arm__shoulder_pan_joint" type="revolute">
    <parent link="base"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28" upper="6.28" effort="150" velocity="3.15"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="0.2125 0.0031 0.136" rpy="0 1.5707963267948966 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.1338857818623325" ixy="0.0012" ixz="-0.0031" iyy="0.1338857818623325" iyz="0.0007" izz="0.0151074"/>
    </inertial>
  </link>
  <joint name="wrist-1" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.28" upper="6.28" effort="150" velocity="3.15"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="0.196125 0.0017 0.0165" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.0312093550698" ixy="-0.0001" ixz="0.0004" iyy="0.0312093550698" iyz="0.0002" izz="0.004095"/>
    </inertial>
  </link>
  <joint name="wrist.1" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425" rpy="0.0000000013 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="150" velocity="3.15"/>
  </joint>
  <link name="tool0"/>
  <joint name="tool0_fixed_joint" type="fixed">
    <parent link="forearm_link"/>
    <child link="tool0"/>
    <origin xyz="0.39225 0 0" rpy="0 0 0"/>
  </joint>
</robot>
