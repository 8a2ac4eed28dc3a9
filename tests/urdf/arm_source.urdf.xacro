<?xml version="1.0"?>
<!-- xacro source, not URDF: refused with the way to expand it (tests/urdf_import_test.cpp). -->
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="length" value="0.4"/>
  <link name="base_link"/>
  <link name="upper">
    <inertial>
      <origin xyz="${length/2} 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
