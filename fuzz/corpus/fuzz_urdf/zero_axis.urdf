<?xml version="1.0"?>
<robot name="twig">
  <link name="base"/><link name="arm"/><link name="slider"/><link name="branch"/><link name="tip"/><link name="spin"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="arm"/><child link="slider"/>
    <origin xyz="0.2 0 0" rpy="0 0 1.5707963267948966"/><axis xyz="0 0 0"/>
    <limit lower="0" upper="0.1" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="arm"/><child link="branch"/>
    <origin xyz="0 0.05 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-7" upper="7" effort="1" velocity="1"/>
    <mimic joint="shoulder" multiplier="2" offset="0.1"/>
  </joint>
  <joint name="tip_joint" type="fixed">
    <parent link="branch"/><child link="tip"/><origin xyz="0 0 0.05"/>
  </joint>
  <joint name="wrist" type="continuous">
    <parent link="arm"/><child link="spin"/><origin xyz="0 0 0.02"/><axis xyz="0 0 -2"/>
  </joint>
</robot>