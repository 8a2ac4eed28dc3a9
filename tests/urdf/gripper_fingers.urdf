<?xml version="1.0"?>
<!-- A hand as published descriptions write one (tests/urdf_import_test.cpp): a palm on a
     wrist joint, a left finger, a right finger that mimics it (a coupled joint), a
     fixed joint that carries a <mimic> (Talos' reduced models: ignored with a warning),
     a moving finger tip without <inertial> (nothing moves with it: --lock it), and a
     finger inertia that breaks the triangle inequality as CAD exports' do (a warning). -->
<robot name="fingers">
  <link name="base_link"/>
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.0412" rpy="0 0 0"/>
      <mass value="0.73"/>
      <inertia ixx="0.0012" ixy="0" ixz="0" iyy="0.00127" iyz="0" izz="0.00058"/>
    </inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="base_link"/>
    <child link="palm"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="12" velocity="2.6"/>
  </joint>
  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.0152 0.0218" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="2.375e-6" ixy="0" ixz="0" iyy="2.375e-6" iyz="0" izz="7.5e-7"/>
    </inertial>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_left"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
  </joint>
  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.0152 0.0218" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="1.0e-6" ixy="0" ixz="0" iyy="2.375e-6" iyz="0" izz="4.2e-6"/>
    </inertial>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="palm"/>
    <child link="finger_right"/>
    <origin xyz="0 0 0.0584" rpy="0 0 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.2"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="camera"/>
  <joint name="camera_joint" type="fixed">
    <parent link="palm"/>
    <child link="camera"/>
    <origin xyz="0.05 0 0.03" rpy="0 0 0"/>
    <mimic joint="wrist" multiplier="1" offset="0"/>
  </joint>
  <link name="tip"/>
  <joint name="tip_joint" type="revolute">
    <parent link="finger_left"/>
    <child link="tip"/>
    <origin xyz="0 0.02 0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
