<?xml version="1.0"?>
<!-- THE First Hand: written by bioaware (docs/kinematics.md). -->
<robot name="THE First Hand" xmlns:bioaware="urn:bioaware:urdf:1">
  <link name="palm">
    <inertial><origin xyz="0 0.0075000000000000006 -0.002" rpy="0 0 0"/><mass value="0.15028000000000005"/><inertia ixx="9.5490416666666714e-05" ixy="0" ixz="0" iyy="9.5490416666666714e-05" iyz="0" izz="0.00018096216666666678"/></inertial>
    <visual><origin xyz="0 0.0074999999999999997 -0.002" rpy="0 0 0"/><geometry><box size="0.085000000000000006 0.085000000000000006 0.02"/></geometry></visual>
    <collision><origin xyz="0 0.0074999999999999997 -0.002" rpy="0 0 0"/><geometry><box size="0.085000000000000006 0.085000000000000006 0.02"/></geometry></collision>
  </link>
  <link name="thumb_link1">
    <inertial><origin xyz="-0.0050000000000000001 0 -0.0050000000000000001" rpy="0 0 0"/><mass value="0.0051876298918828653"/><inertia ixx="2.5579112465969302e-07" ixy="0" ixz="-1.0406182897220718e-07" iyy="3.5985295363190019e-07" iyz="0" izz="2.5579112465969302e-07"/></inertial>
    <visual><origin xyz="-0.0050000000000000001 0 -0.0050000000000000001" rpy="-3.1415926535897931 -0.78539816339744795 3.1415926535897931"/><geometry><cylinder radius="0.0080000000000000002" length="0.014142135623730951"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="-0.01 0 -0.01" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="-0.0050000000000000001 0 -0.0050000000000000001" rpy="-3.1415926535897931 -0.78539816339744795 3.1415926535897931"/><geometry><cylinder radius="0.0080000000000000002" length="0.014142135623730951"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="-0.01 0 -0.01" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="thumb_link2">
    <inertial><origin xyz="1.4603913079832186e-18 0.023849999999999996 0" rpy="0 0 0"/><mass value="0.012204727223238733"/><inertia ixx="3.6957916729425149e-06" ixy="-2.0326168705635587e-22" ixz="0" iyy="3.7627641029087369e-07" iyz="0" izz="3.6957916729425149e-06"/></inertial>
    <visual><origin xyz="1.4603913079832186e-18 0.02385 0" rpy="-1.5707963267948963 6.123233995736766e-17 -6.1232339957367648e-17"/><geometry><cylinder radius="0.0080000000000000002" length="0.047699999999999999"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="2.9207826159664372e-18 0.047699999999999999 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="1.4603913079832186e-18 0.02385 0" rpy="-1.5707963267948963 6.123233995736766e-17 -6.123233995736764