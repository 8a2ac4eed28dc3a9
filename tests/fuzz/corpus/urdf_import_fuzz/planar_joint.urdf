<?xml version="1.0"?>
<!-- A planar joint (3 coordinates in one joint): rejected. -->
<robot name="planar">
  <link name="world"/>
  <link name="puck">
    <inertial><mass value="1.0"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="table_slide" type="planar">
    <parent link="world"/>
    <child link="puck"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
