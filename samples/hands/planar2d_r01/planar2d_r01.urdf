<?xml version="1.0"?>
<!-- Dexplan sample: the two-finger planar hand of Hertkorn, Roa, Borst (ICRA 2013), Table I.
     Frame H = palm: x to the right, y up (away from the palm), z out of the plane.
     Two fingers of two revolute joints about z, links 1 and 1, base joints at x = -0.5 and x = +0.5,
     joint limits 0..180 degrees, effort 1 N·m. See docs/hand-profile.md for the joint-angle convention. -->
<robot name="planar2d_r01">
  <material name="palm"><color rgba="0.55 0.57 0.62 1"/></material>
  <material name="finger"><color rgba="0.80 0.62 0.45 1"/></material>
  <material name="tip"><color rgba="0.85 0.25 0.20 1"/></material>
  <link name="palm">
    <visual>
      <origin xyz="0 -0.025 0" rpy="0 0 0"/>
      <geometry><box size="2 0.05 0.02"/></geometry>
      <material name="palm"/>
    </visual>
    <collision>
      <!-- x from -1 to 1, top face at y = 0 -->
      <origin xyz="0 -0.025 0" rpy="0 0 0"/>
      <geometry><box size="2 0.05 0.02"/></geometry>
    </collision>
  </link>

  <!-- left finger: q1 from the palm's outward direction up, q2 bends toward the other finger -->
  <joint name="left_j1" type="revolute">
    <parent link="palm"/>
    <child link="left_proximal"/>
    <origin xyz="-0.5 0 0" rpy="0 0 3.14159265358979"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.14159265358979" effort="1" velocity="1"/>
  </joint>
  <link name="left_proximal">
    <visual>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <geometry><box size="1 0.016 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <geometry><box size="1 0.016 0.02"/></geometry>
    </collision>
  </link>
  <joint name="left_j2" type="revolute">
    <parent link="left_proximal"/>
    <child link="left_distal"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="0" upper="3.14159265358979" effort="1" velocity="1"/>
  </joint>
  <link name="left_distal">
    <visual>
      <origin xyz="0.49 0 0" rpy="0 0 0"/>
      <geometry><box size="0.98 0.016 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <!-- stops 0.02 short of the fingertip centre: near the tip only the fingertip sphere touches -->
      <origin xyz="0.49 0 0" rpy="0 0 0"/>
      <geometry><box size="0.98 0.016 0.02"/></geometry>
    </collision>
  </link>

  <!-- right finger: q1 from the palm's outward direction up, q2 bends toward the other finger -->
  <joint name="right_j1" type="revolute">
    <parent link="palm"/>
    <child link="right_proximal"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.14159265358979" effort="1" velocity="1"/>
  </joint>
  <link name="right_proximal">
    <visual>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <geometry><box size="1 0.016 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <collision>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <geometry><box size="1 0.016 0.02"/></geometry>
    </collision>
  </link>
  <joint name="right_j2" type="revolute">
    <parent link="right_proximal"/>
    <child link="right_distal"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="3.14159265358979" effort="1" velocity="1"/>
  </joint>
  <link name="right_distal">
    <visual>
      <origin xyz="0.49 0 0" rpy="0 0 0"/>
      <geometry><box size="0.98 0.016 0.02"/></geometry>
      <material name="finger"/>
    </visual>
    <visual>
      <origin xyz="1 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.01"/></geometry>
      <material name="tip"/>
    </visual>
    <collision>
      <!-- stops 0.02 short of the fingertip centre: near the tip only the fingertip sphere touches -->
      <origin xyz="0.49 0 0" rpy="0 0 0"/>
      <geometry><box size="0.98 0.016 0.02"/></geometry>
    </collision>
  </link>
</robot>
