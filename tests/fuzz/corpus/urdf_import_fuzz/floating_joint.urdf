<?xml version="1.0"?>
<!-- A floating base: rejected (eomgen models fixed-base mechanisms). -->
<robot name="floating">
  <link name="world"/>
  <link name="body">
    <inertial><mass value="1.0"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="free_flyer" type="floating">
    <parent link="world"/>
    <child link="body"/>
  </joint>
</robot>
