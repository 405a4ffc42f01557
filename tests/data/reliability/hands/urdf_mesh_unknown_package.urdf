<?xml version="1.0"?>
<robot name="tiny">
  <link name="palm">
    <collision><geometry><box size="0.1 0.1 0.01"/></geometry></collision>
  </link>
  <link name="proximal">
    <collision><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.005" length="0.05"/></geometry></collision>
  </link>
  <link name="tip">
    <collision><geometry><mesh filename="package://no_such_package/meshes/tip.stl"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="palm"/>
    <child link="proximal"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="proximal"/>
    <child link="tip"/>
    <origin xyz="0 0 0.05"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5" effort="1" velocity="1"/>
  </joint>
</robot>
