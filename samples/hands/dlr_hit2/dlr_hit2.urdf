<?xml version="1.0"?>
<!-- Dexplan sample: DLR/HIT Hand II, written from the published figures (Hertkorn, Roa, Borst,
     ICRA 2013, Table I): per finger abduction -20..20 deg, proximal flexion 0..85 deg, middle flexion
     0..65 deg and a distal joint coupled 1:1 to the middle one; links 0.055, 0.025 and 0.025 m (the
     last from the distal joint to the fingertip centre); 2.4 N·m; fingertip radius 0.011 m.
     The palm layout is an APPROXIMATION (no public model exists): see docs/hand-profile.md.
     Frame H at the wrist: z along the fingers, y out of the palm (palm normal), x toward the thumb side. -->
<robot name="dlr_hit2">
  <material name="palm"><color rgba="0.55 0.57 0.62 1"/></material>
  <material name="link"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="tip"><color rgba="0.20 0.22 0.25 1"/></material>
  <link name="palm">
    <visual>
      <origin xyz="0.02 -0.012 0.057" rpy="0 0 0"/>
      <geometry><box size="0.13 0.024 0.114"/></geometry>
      <material name="palm"/>
    </visual>
    <collision>
      <!-- front face at y = 0, top at z = 0.114, just below the finger bases -->
      <origin xyz="0.02 -0.012 0.057" rpy="0 0 0"/>
      <geometry><box size="0.13 0.024 0.114"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.0955 -0.012 0.1" rpy="0 0 0"/>
      <geometry><box size="0.021 0.024 0.024"/></geometry>
      <material name="palm"/>
    </visual>
    <collision>
      <!-- the thumb's mount on the side of the palm, behind the thumb's base joint -->
      <origin xyz="0.0955 -0.012 0.1" rpy="0 0 0"/>
      <geometry><box size="0.021 0.024 0.024"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.012 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.04"/></geometry>
      <material name="palm"/>
    </visual>
  </link>

  <!-- thumb -->
  <joint name="thumb_abduction" type="revolute">
    <parent link="palm"/>
    <child link="thumb_base"/>
    <origin xyz="0.106 0 0.1" rpy="1.596 0.014 -2.369"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.4" velocity="1"/>
  </joint>
  <link name="thumb_base"/>
  <joint name="thumb_proximal" type="revolute">
    <parent link="thumb_base"/>
    <child link="thumb_proximal_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.48353" effort="2.4" velocity="1"/>
  </joint>
  <link name="thumb_proximal_link">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
    </collision>
  </link>
  <joint name="thumb_middle" type="revolute">
    <parent link="thumb_proximal_link"/>
    <child link="thumb_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
  </joint>
  <link name="thumb_middle_link">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
    </collision>
  </link>
  <joint name="thumb_distal" type="revolute">
    <parent link="thumb_middle_link"/>
    <child link="thumb_distal_link"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
    <mimic joint="thumb_middle" multiplier="1" offset="0"/>
  </joint>
  <link name="thumb_distal_link">
    <visual>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="tip"/>
    </visual>
    <!-- no collision shape near the fingertip: there the fingertip sphere (r = 0.011) is what touches -->
  </link>

  <!-- index -->
  <joint name="index_abduction" type="revolute">
    <parent link="palm"/>
    <child link="index_base"/>
    <origin xyz="0.066 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.4" velocity="1"/>
  </joint>
  <link name="index_base"/>
  <joint name="index_proximal" type="revolute">
    <parent link="index_base"/>
    <child link="index_proximal_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.48353" effort="2.4" velocity="1"/>
  </joint>
  <link name="index_proximal_link">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
    </collision>
  </link>
  <joint name="index_middle" type="revolute">
    <parent link="index_proximal_link"/>
    <child link="index_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
  </joint>
  <link name="index_middle_link">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
    </collision>
  </link>
  <joint name="index_distal" type="revolute">
    <parent link="index_middle_link"/>
    <child link="index_distal_link"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
    <mimic joint="index_middle" multiplier="1" offset="0"/>
  </joint>
  <link name="index_distal_link">
    <visual>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="tip"/>
    </visual>
    <!-- no collision shape near the fingertip: there the fingertip sphere (r = 0.011) is what touches -->
  </link>

  <!-- middle -->
  <joint name="middle_abduction" type="revolute">
    <parent link="palm"/>
    <child link="middle_base"/>
    <origin xyz="0.034 0 0.124" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.4" velocity="1"/>
  </joint>
  <link name="middle_base"/>
  <joint name="middle_proximal" type="revolute">
    <parent link="middle_base"/>
    <child link="middle_proximal_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.48353" effort="2.4" velocity="1"/>
  </joint>
  <link name="middle_proximal_link">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
    </collision>
  </link>
  <joint name="middle_middle" type="revolute">
    <parent link="middle_proximal_link"/>
    <child link="middle_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
  </joint>
  <link name="middle_middle_link">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
    </collision>
  </link>
  <joint name="middle_distal" type="revolute">
    <parent link="middle_middle_link"/>
    <child link="middle_distal_link"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
    <mimic joint="middle_middle" multiplier="1" offset="0"/>
  </joint>
  <link name="middle_distal_link">
    <visual>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="tip"/>
    </visual>
    <!-- no collision shape near the fingertip: there the fingertip sphere (r = 0.011) is what touches -->
  </link>

  <!-- ring -->
  <joint name="ring_abduction" type="revolute">
    <parent link="palm"/>
    <child link="ring_base"/>
    <origin xyz="0.002 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.4" velocity="1"/>
  </joint>
  <link name="ring_base"/>
  <joint name="ring_proximal" type="revolute">
    <parent link="ring_base"/>
    <child link="ring_proximal_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.48353" effort="2.4" velocity="1"/>
  </joint>
  <link name="ring_proximal_link">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
    </collision>
  </link>
  <joint name="ring_middle" type="revolute">
    <parent link="ring_proximal_link"/>
    <child link="ring_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
  </joint>
  <link name="ring_middle_link">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
    </collision>
  </link>
  <joint name="ring_distal" type="revolute">
    <parent link="ring_middle_link"/>
    <child link="ring_distal_link"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
    <mimic joint="ring_middle" multiplier="1" offset="0"/>
  </joint>
  <link name="ring_distal_link">
    <visual>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="tip"/>
    </visual>
    <!-- no collision shape near the fingertip: there the fingertip sphere (r = 0.011) is what touches -->
  </link>

  <!-- little -->
  <joint name="little_abduction" type="revolute">
    <parent link="palm"/>
    <child link="little_base"/>
    <origin xyz="-0.03 0 0.112" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.4" velocity="1"/>
  </joint>
  <link name="little_base"/>
  <joint name="little_proximal" type="revolute">
    <parent link="little_base"/>
    <child link="little_proximal_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.48353" effort="2.4" velocity="1"/>
  </joint>
  <link name="little_proximal_link">
    <visual>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0275" rpy="0 0 0"/>
      <geometry><cylinder radius="0.009" length="0.043"/></geometry>
    </collision>
  </link>
  <joint name="little_middle" type="revolute">
    <parent link="little_proximal_link"/>
    <child link="little_middle_link"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
  </joint>
  <link name="little_middle_link">
    <visual>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0085" length="0.017"/></geometry>
    </collision>
  </link>
  <joint name="little_distal" type="revolute">
    <parent link="little_middle_link"/>
    <child link="little_distal_link"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="1.134464" effort="2.4" velocity="1"/>
    <mimic joint="little_middle" multiplier="1" offset="0"/>
  </joint>
  <link name="little_distal_link">
    <visual>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
      <material name="link"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0095" rpy="0 0 0"/>
      <geometry><cylinder radius="0.008" length="0.013"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
      <material name="tip"/>
    </visual>
    <!-- no collision shape near the fingertip: there the fingertip sphere (r = 0.011) is what touches -->
  </link>
</robot>
