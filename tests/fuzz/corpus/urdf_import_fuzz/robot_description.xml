<?xml version="1.0"?>
<!-- A URDF saved as .xml (as `rosparam get /robot_description` writes it): read as
     URDF by its content (tests/urdf_import_test.cpp). -->
<robot name="pendulum" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base_link"/>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -0.45" rpy="0 0 0"/>
      <mass value="1.25"/>
      <inertia ixx="0.0021" ixy="0" ixz="0" iyy="0.0021" iyz="0" izz="0.0011"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.45" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.05" length="0.1"/></geometry>
    </visual>
  </link>
  <joint name="pivot" type="continuous">
    <parent link="base_link"/>
    <child link="bob"/>
    <origin xyz="0 0 1.2" rpy="1.57079632679 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
