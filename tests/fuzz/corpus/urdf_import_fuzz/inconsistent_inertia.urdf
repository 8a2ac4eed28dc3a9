<?xml version="1.0"?>
<!-- One link whose inertia breaks the triangle inequality (0.01 + 0.02 < 0.05):
     rejected by default, accepted with a warning under --allow-inconsistent-inertia
     (tests/urdf_import_test.cpp). -->
<robot name="inconsistent_inertia">
  <link name="base_link"/>
  <link name="arm">
    <inertial>
      <origin xyz="0.2 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" iyy="0.05" izz="0.02" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="3"/>
  </joint>
</robot>
