<?xml version="1.0"?>
<!--
  KUKA LBR iiwa 7 R800, the URDF version of models/kuka_iiwa7.yaml (same DH table
  and inertial values; see that file for the sources: the DH table as in Sturz,
  Affolter & Smith, IFAC-PapersOnLine 50(1), 2017, and the CAD inertial estimates of
  the iiwa_stack ROS package). A representative 7-dof arm, not an identified model.
  Written by scripts/arm_models.py from the same table as models/kuka_iiwa7.yaml.
  Frames: see scripts/arm_models.py. Units: m, kg, kg m^2. -->
<robot name="kuka_iiwa7">
  <link name="base_link"/>
  <link name="link1">
    <inertial>
      <origin xyz="0 0.12 0.37" rpy="-1.5707963267948966 0 0"/>
      <mass value="3.4525"/>
      <inertia ixx="0.02183" iyy="0.007703" izz="0.02083" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.0003 -0.042 0.059" rpy="1.5707963267948966 0 0"/>
      <mass value="3.4821"/>
      <inertia ixx="0.02076" iyy="0.02179" izz="0.00779" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0 -0.13 0.43" rpy="1.5707963267948966 0 0"/>
      <mass value="4.05623"/>
      <inertia ixx="0.03204" iyy="0.00972" izz="0.03042" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 0.034 -0.067" rpy="-1.5707963267948966 0 0"/>
      <mass value="3.4822"/>
      <inertia ixx="0.02178" iyy="0.02075" izz="0.007785" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0.0001 0.076 0.379" rpy="-1.5707963267948966 0 0"/>
      <mass value="2.1633"/>
      <inertia ixx="0.01287" iyy="0.005708" izz="0.01112" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 -0.0004 0.0006" rpy="1.5707963267948966 0 0"/>
      <mass value="2.3466"/>
      <inertia ixx="0.006509" iyy="0.006259" izz="0.004527" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.146" rpy="0 0 0"/>
      <mass value="3.129"/>
      <inertia ixx="0.01464" iyy="0.01465" izz="0.002872" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.71"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link1"/>
    <origin xyz="0 0 0.34" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.71"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.71"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.4" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.71"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.71"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.4" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.71"/>
  </joint>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <`xis xyz="0 0 0"/>
    <limit lower="-2.96" upper="2.96" effort="176" velocity="1.71"/>
  </joint>
  <link name="flange"/>
  <joint name="flange_joÿÿÿÿÿÿÿÿint" type="fixed">
    <parent link="link7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.126" rpy="0 0 0"/>
  </joint>
</robot>
