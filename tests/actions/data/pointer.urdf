<?xml version="1.0"?>
<!-- A second, smaller robot for tests: a turning column with a head and one two-joint arm. -->
<robot name="pointer">
  <link name="base"><collision><origin xyz="0 0 0.5"/><geometry><cylinder radius="0.1" length="1.0"/></geometry></collision></link>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="body"/><origin xyz="0 0 1.0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" velocity="1.0" effort="10"/>
  </joint>
  <link name="body"><collision><origin xyz="0 0 0.15"/><geometry><box size="0.15 0.2 0.3"/></geometry></collision></link>
  <joint name="nod" type="revolute">
    <parent link="body"/><child link="face"/><origin xyz="0 0 0.35"/><axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1.5" effort="5"/>
  </joint>
  <link name="face"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.12 0.1"/></geometry></collision></link>
  <joint name="arm_lift" type="revolute">
    <parent link="body"/><child link="arm"/><origin xyz="0 -0.15 0.25"/><axis xyz="0 -1 0"/>
    <limit lower="-0.5" upper="2.5" velocity="2.0" effort="5"/>
  </joint>
  <link name="arm"><collision><origin xyz="0 0 -0.12"/><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision></link>
  <joint name="arm_bend" type="revolute">
    <parent link="arm"/><child link="forearm"/><origin xyz="0 0 -0.25"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.0" velocity="2.0" effort="5"/>
  </joint>
  <link name="forearm"><collision><origin xyz="0 0 -0.1"/><geometry><cylinder radius="0.025" length="0.18"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed"><parent link="forearm"/><child link="tip"/><origin xyz="0 0 -0.2"/></joint>
  <link name="tip"/>
</robot>
