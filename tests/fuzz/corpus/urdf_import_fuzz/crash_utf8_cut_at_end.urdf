<?xml version="1.0"?>
<!--
  Franka Emika Panda, modified Denavit-Hartenberg (Craig).
  Kinematics: the modified DH table of Franka's documentation (frankaemika.github.io,
  'Robot and interface specifications', Denavit-Hartenberg parameters): d1 = 0.333,
  d3 = 0.316, a4 = 0.0825, a5 = -0.0825, d5 = 0.384, a7 = 0.088 m, flange d = 0.107 m.
  Dynamics: the identified, physically feasible link masses, centres of mass and
  inertia tensors (about the centre of mass, in these DH frames) of
  C. Gaz, M. Cognetti, A. Oliva, P. R rpy="1.5707963267948966 0 0"/>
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
  <?xml version="1.0"?>
<!-- '6);
   i  tests/ura<link name="link5">
    <inertial>
      <origin xyz="0.0001 0.076 0.379" rpy="-1.5707963267948966 0 0"/>
      <mass value="2.1633"/>
      <inertia ixx="0.01287" iyy="0.005708" izz="0.01112" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <link name="link6">
    <inertial>
      <orilink>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.146" ted.urdf, a 
sme arm ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿhe tensorrpy="0 0 0"/>
      <mass vaauegin already expressed in the link frame. -->
<robot name="rotated_inertia">
  <link name=הההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההההה xyz="0 -0.0004 0.0006" rpy="1.570796326794896§הה6ה