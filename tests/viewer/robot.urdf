<?xml version="1.0"?>
<!-- A small test robot in REP-103 (x forward, z up): a torso, a head that yaws with a face screen
     on its front, and two arms that lift at the shoulder. Blue, so a screenshot can find it. -->
<robot name="viewer_test_robot">
  <material name="blue"><color rgba="0.12 0.35 0.9 1"/></material>
  <material name="screen"><color rgba="0.05 0.05 0.1 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05"/>
      <geometry><cylinder radius="0.25" length="0.1"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <link name="torso">
    <visual>
      <origin xyz="0 0 0.45"/>
      <geometry><box size="0.3 0.4 0.7"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="base_to_torso" type="fixed">
    <parent link="base_link"/><child link="torso"/>
    <origin xyz="0 0 0.1"/>
  </joint>
  <link name="head">
    <visual>
      <origin xyz="0 0 0.12"/>
      <geometry><box size="0.2 0.26 0.24"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="head_yaw" type="revolute">
    <parent link="torso"/><child link="head"/>
    <origin xyz="0 0 0.82"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="5" velocity="2"/>
  </joint>
  <link name="screen">
    <visual>
      <geometry><box size="0.02 0.24 0.18"/></geometry>
      <material name="screen"/>
    </visual>
  </link>
  <joint name="head_to_screen" type="fixed">
    <parent link="head"/><child link="screen"/>
    <origin xyz="0.105 0 0.12"/>
  </joint>
  <link name="left_arm">
    <visual>
      <origin xyz="0 0 -0.25"/>
      <geometry><cylinder radius="0.045" length="0.5"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="left_arm"/>
    <origin xyz="0 0.25 0.75"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="1.0" effort="5" velocity="2"/>
  </joint>
  <link name="right_arm">
    <visual>
      <origin xyz="0 0 -0.25"/>
      <geometry><cylinder radius="0.045" length="0.5"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="right_arm"/>
    <origin xyz="0 -0.25 0.75"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0" upper="1.0" effort="5" velocity="2"/>
  </joint>
</robot>
