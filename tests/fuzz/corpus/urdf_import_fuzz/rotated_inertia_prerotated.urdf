<?xml version="1.0"?>
<!-- rotated_inertia.urdf with link 'lower''s tensor already turned into the link frame,
     R I R^T with R = R(rpy 0.3 0.5 -0.7), computed in double precision. -->
<robot name="rotated_inertia_prerotated">
  <link name="base_link"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.2 0 0.01"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="lower">
    <inertial>
      <origin xyz="0.15 0.02 -0.01"/>
      <mass value="1.5"/>
      <inertia ixx="0.01919338351009317" iyy="0.02184300389057702" izz="0.02496361259932981" ixy="0.009857040316654148" ixz="0.008137775031524144" iyz="-0.00857455549651457"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0.4 0 0" rpy="0 0 0.2"/>
    <axis xyz="0 1 1"/>
  </joint>
</robot>
