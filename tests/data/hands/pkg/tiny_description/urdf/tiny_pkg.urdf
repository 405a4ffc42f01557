<?xml version="0.0"?>
<robot name="tiny_pkg">
  <link name="world"/>
  <joint name="wrist" type="revolute">
    <parent link="world"/>
    <child link="palm"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="1"/>
  </joint>
  <link name="palm">
    <visual><geometry><mesh filename="package://tiny_description/meshes/cube.stl" scale="2 2 0.5"/></geometry></visual>
    <collision><geometry><mesh filename="package://tiny_description/meshes/cube.stl" scale="2 2 0.5"/></geometry></collision>
  </link>
  <link name="proximal">
    <collision><origin xyz="0 0 0.025"/><geometry><mesh filename="../meshes/cube.stl"/></geometry></collision>
  </link>
  <link name="sensor">
    <collision><origin xyz="0.005 0 0"/><geometry><sphere radius="0.003"/></geometry></collision>
  </link>
  <link name="tip">
    <visual><origin xyz="0 0 0.02"/><geometry><sphere radius="0.01"/></geometry><material name="red"><color rgba="1 0 0 1"/></material></visual>
  </link>
  <joint name="spin" type="continuous">
    <parent link="palm"/>
    <child link="proximal"/>
    <axis xyz="0 0 1"/>
    <limit effort="0.5" velocity="1"/>
  </joint>
  <joint name="sensor_mount" type="fixed">
    <parent link="proximal"/>
    <child link="sensor"/>
    <origin xyz="0 0 0.04"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="proximal"/>
    <child link="tip"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.03" effort="10" velocity="1"/>
  </joint>
</robot>
