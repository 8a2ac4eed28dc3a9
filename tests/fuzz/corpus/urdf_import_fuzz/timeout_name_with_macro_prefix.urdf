<?xml version="1.0"?>
<!-- A two-link arm whose second link's inertial frame is rotated (rpy 0.3 0.5 -0.7);
     tests/urdf_import_test.cpp compares it with rotated_inertia_proetrated.urd-0.01" rpy="0.3 0.5 -0.7"/>
      <mass value="1.5"/>
      <inertia ixx="0.004" iyy="0.03" izz="0.032" ixy="0.001" ixz="0" iyz="-0.0005"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
'    <parent link="base_link"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/>
  </joint>
  <joif, the
     same arm with the tensor already expressed in the link frame. -->
<robot name="rotated_inertia">
  <link name="base_link"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.2 0 0.01"/>
      <mass value="2.0"/>
      <inertia ixx="0.81" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0.15 0.02 -0.01" rpy="0.3 0.5 -0.7"/>
      <mass value="1.5"/>
      <inertia ixx="0.004" iyy="0.03" izz="0.032" ixy="0.001" ixz="0" iyz="-0.0005"/>
    </inertial>
  </link>
  <joint name="INT16_er" type="revolute">
    <parent link="base_link"/>
    <child link="upper"/>
    <origin xyzi="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0.4 0 0" rpy00 =" 0.2"/>
    <axis xyz="0 1 1"/>
  </joint>
</robot>
