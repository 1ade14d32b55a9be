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
    <collision><origin xyz="1.4603913079832186e-18 0.02385 0" rpy="-1.5707963267948963 6.123233995736766e-17 -6.1232339957367648e-17"/><geometry><cylinder radius="0.0080000000000000002" length="0.047699999999999999"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="2.9207826159664372e-18 0.047699999999999999 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="thumb_link3">
    <inertial><origin xyz="0.018599999999999998 0 0" rpy="0 0 0"/><mass value="0.010009130949497898"/><inertia ixx="3.0601732953116698e-07" ixy="0" ixz="0" iyy="2.0991595516688639e-06" iyz="0" izz="2.0991595516688639e-06"/></inertial>
    <visual><origin xyz="0.018599999999999998 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.037199999999999997"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.037199999999999997 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.018599999999999998 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.037199999999999997"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.037199999999999997 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="thumb_link4">
    <inertial><origin xyz="0.014999999999999998 0 0" rpy="0 0 0"/><mass value="0.0085035792189327546"/><inertia ixx="2.5783967415308238e-07" ixy="0" ixz="0" iyy="1.330545282180747e-06" iyz="0" izz="1.330545282180747e-06"/></inertial>
    <visual><origin xyz="0.014999999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.029999999999999999"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.029999999999999999 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.014999999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.029999999999999999"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.029999999999999999 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="thumb_tip">
  </link>
  <link name="index_link1">
    <inertial><origin xyz="0.0025000000000000001 0 0" rpy="0 0 0"/><mass value="0.0032759690433593405"/><inertia ixx="9.0556148534733092e-08" ixy="0" ixz="0" iyy="1.2340296580458602e-07" iyz="0" izz="1.2340296580458602e-07"/></inertial>
    <visual><origin xyz="0.0025000000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0050000000000000001"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.0050000000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0025000000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0050000000000000001"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.0050000000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="index_link2">
    <inertial><origin xyz="0.0252 0 0" rpy="0 0 0"/><mass value="0.012769309122200662"/><inertia ixx="3.9434303105765542e-07" ixy="0" ixz="0" iyy="4.2102542252788462e-06" iyz="0" izz="4.2102542252788462e-06"/></inertial>
    <visual><origin xyz="0.0252 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0504"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.0504 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0252 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0504"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.0504 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="index_link3">
    <inertial><origin xyz="0.013599999999999999 0 0" rpy="0 0 0"/><mass value="0.0079180868792685325"/><inertia ixx="2.3910391928382729e-07" ixy="0" ixz="0" iyy="1.0933115927133331e-06" iyz="0" izz="1.0933115927133331e-06"/></inertial>
    <visual><origin xyz="0.013599999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.027199999999999998"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.027199999999999998 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.013599999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.027199999999999998"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.027199999999999998 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="index_link4">
    <inertial><origin xyz="0.0091999999999999998 0 0" rpy="0 0 0"/><mass value="0.0060779680974666905"/><inertia ixx="1.8022011826616834e-07" ixy="0" ixz="0" iyy="5.3911688546879949e-07" iyz="0" izz="5.3911688546879949e-07"/></inertial>
    <visual><origin xyz="0.0091999999999999998 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0184"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.0184 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0091999999999999998 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0184"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.0184 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="index_tip">
  </link>
  <link name="medium_link1">
    <inertial><origin xyz="0.0263 0 0" rpy="0 0 0"/><mass value="0.013229338817651122"/><inertia ixx="4.0906398131207015e-07" ixy="0" ixz="0" iyy="4.6637652999447727e-06" iyz="0" izz="4.6637652999447727e-06"/></inertial>
    <visual><origin xyz="0.0263 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.052600000000000001"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.052600000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0263 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.052600000000000001"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.052600000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="medium_link2">
    <inertial><origin xyz="0.016150000000000001 0 0" rpy="0 0 0"/><mass value="0.0089845193550855112"/><inertia ixx="2.7322975850997052e-07" ixy="0" ixz="0" iyy="1.5502503590952826e-06" iyz="0" izz="1.5502503590952826e-06"/></inertial>
    <visual><origin xyz="0.016150000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.032300000000000002"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.032300000000000002 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.016150000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.032300000000000002"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.032300000000000002 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="medium_link3">
    <inertial><origin xyz="0.01025 0 0" rpy="0 0 0"/><mass value="0.0065170873522148575"/><inertia ixx="1.9427193441810966e-07" ixy="0" ixz="0" iyy="6.473162357714603e-07" iyz="0" izz="6.473162357714603e-07"/></inertial>
    <visual><origin xyz="0.01025 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.020500000000000001"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.020500000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.01025 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.020500000000000001"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.020500000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="medium_tip">
  </link>
  <link name="ring_link1">
    <inertial><origin xyz="0.0025000000000000001 0 0" rpy="0 0 0"/><mass value="0.0032759690433593405"/><inertia ixx="9.0556148534733092e-08" ixy="0" ixz="0" iyy="1.2340296580458602e-07" iyz="0" izz="1.2340296580458602e-07"/></inertial>
    <visual><origin xyz="0.0025000000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0050000000000000001"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.0050000000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0025000000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0050000000000000001"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.0050000000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="ring_link2">
    <inertial><origin xyz="0.0246 0 0" rpy="0 0 0"/><mass value="0.012518383833773138"/><inertia ixx="3.8631342182797464e-07" ixy="0" ixz="0" iyy="3.9759803389913718e-06" iyz="0" izz="3.9759803389913718e-06"/></inertial>
    <visual><origin xyz="0.0246 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.049200000000000001"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.049200000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0246 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.049200000000000001"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.049200000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="ring_link3">
    <inertial><origin xyz="0.015699999999999999 0 0" rpy="0 0 0"/><mass value="0.0087963253887648665"/><inertia ixx="2.6720755158770992e-07" ixy="0" ixz="0" iyy="1.4615189427430673e-06" iyz="0" izz="1.4615189427430673e-06"/></inertial>
    <visual><origin xyz="0.015699999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.031399999999999997"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.031399999999999997 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.015699999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.031399999999999997"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.031399999999999997 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="ring_link4">
    <inertial><origin xyz="0.010150000000000001 0 0" rpy="0 0 0"/><mass value="0.0064752664708102696"/><inertia ixx="1.9293366621316286e-07" ixy="0" ixz="0" iyy="6.3640764221515308e-07" iyz="0" izz="6.3640764221515308e-07"/></inertial>
    <visual><origin xyz="0.010149999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.020299999999999999"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.020299999999999999 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.010149999999999999 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.020299999999999999"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.020299999999999999 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="ring_tip">
  </link>
  <link name="little_link1">
    <inertial><origin xyz="0.0050000000000000001 -6.123233995736766e-19 0.0050000000000000001" rpy="0 0 0"/><mass value="0.0051876298918828653"/><inertia ixx="2.5579112465969302e-07" ixy="1.2743898576423279e-23" ixz="-1.0406182897220718e-07" iyy="3.5985295363190019e-07" iyz="1.2743898576423279e-23" izz="2.5579112465969302e-07"/></inertial>
    <visual><origin xyz="0.0050000000000000001 -6.123233995736766e-19 0.0050000000000000001" rpy="1.2246467991473535e-16 0.7853981633974485 5.0726531332363355e-17"/><geometry><cylinder radius="0.0080000000000000002" length="0.014142135623730951"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.01 -1.2246467991473532e-18 0.01" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0050000000000000001 -6.123233995736766e-19 0.0050000000000000001" rpy="1.2246467991473535e-16 0.7853981633974485 5.0726531332363355e-17"/><geometry><cylinder radius="0.0080000000000000002" length="0.014142135623730951"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.01 -1.2246467991473532e-18 0.01" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="little_link2">
    <inertial><origin xyz="1.5308084989341915e-19 0.0025000000000000001 0" rpy="0 0 0"/><mass value="0.0032759690433593405"/><inertia ixx="1.2340296580458602e-07" ixy="-2.0112874815851698e-24" ixz="0" iyy="9.0556148534733092e-08" iyz="0" izz="1.2340296580458602e-07"/></inertial>
    <visual><origin xyz="1.5308084989341915e-19 0.0025000000000000001 0" rpy="-1.5707963267948963 6.123233995736766e-17 -6.1232339957367648e-17"/><geometry><cylinder radius="0.0080000000000000002" length="0.0050000000000000001"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="3.061616997868383e-19 0.0050000000000000001 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="1.5308084989341915e-19 0.0025000000000000001 0" rpy="-1.5707963267948963 6.123233995736766e-17 -6.1232339957367648e-17"/><geometry><cylinder radius="0.0080000000000000002" length="0.0050000000000000001"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="3.061616997868383e-19 0.0050000000000000001 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="little_link3">
    <inertial><origin xyz="0.019550000000000001 0 0" rpy="0 0 0"/><mass value="0.010406429322841479"/><inertia ixx="3.1873087747816153e-07" ixy="0" ixz="0" iyy="2.3436559773785703e-06" iyz="0" izz="2.3436559773785703e-06"/></inertial>
    <visual><origin xyz="0.019550000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.039100000000000003"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.039100000000000003 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.019550000000000001 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.039100000000000003"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.039100000000000003 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="little_link4">
    <inertial><origin xyz="0.0111 0 0" rpy="0 0 0"/><mass value="0.0068725648441538504"/><inertia ixx="2.0564721416015741e-07" ixy="0" ixz="0" iyy="7.4538625494131925e-07" iyz="0" izz="7.4538625494131925e-07"/></inertial>
    <visual><origin xyz="0.0111 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.022200000000000001"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.022200000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0111 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.022200000000000001"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.022200000000000001 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="little_link5">
    <inertial><origin xyz="0.0088500000000000002 0 0" rpy="0 0 0"/><mass value="0.0059315950125506355"/><inertia ixx="1.7553617954885454e-07" ixy="0" ixz="0" iyy="5.0607645494341062e-07" iyz="0" izz="5.0607645494341062e-07"/></inertial>
    <visual><origin xyz="0.0088500000000000002 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0177"/></geometry></visual>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <visual><origin xyz="0.0177 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></visual>
    <collision><origin xyz="0.0088500000000000002 0 0" rpy="0 1.5707963267948963 0"/><geometry><cylinder radius="0.0080000000000000002" length="0.0177"/></geometry></collision>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
    <collision><origin xyz="0.0177 0 0" rpy="0 0 0"/><geometry><sphere radius="0.0080000000000000002"/></geometry></collision>
  </link>
  <link name="little_tip">
  </link>
  <joint name="thumb_j1" type="revolute">
    <parent link="palm"/><child link="thumb_link1"/>
    <origin xyz="0.025000000000000001 -0.029999999999999999 0" rpy="-2.0943951023931957 1.5707963267948966 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.52359877559829882" effort="0" velocity="0"/>
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_link1"/><child link="thumb_link2"/>
    <origin xyz="-0.01 0 -0.01" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.2217304763960306" effort="0" velocity="0"/>
  </joint>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_link2"/><child link="thumb_link3"/>
    <origin xyz="2.9207826159664372e-18 0.047699999999999999 0" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.6580627893946132" effort="0" velocity="0"/>
  </joint>
  <joint name="thumb_j4" type="revolute">
    <parent link="thumb_link3"/><child link="thumb_link4"/>
    <origin xyz="0.037199999999999997 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_link4"/><child link="thumb_tip"/>
    <origin xyz="0.029999999999999999 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="palm"/><child link="index_link1"/>
    <origin xyz="0.028000000000000001 0.044999999999999998 0" rpy="3.1415926535897931 0 1.5707963267948963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="0" velocity="0"/>
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_link1"/><child link="index_link2"/>
    <origin xyz="0.0050000000000000001 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_link2"/><child link="index_link3"/>
    <origin xyz="0.0504 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="index_j4" type="revolute">
    <parent link="index_link3"/><child link="index_link4"/>
    <origin xyz="0.027199999999999998 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
    <mimic joint="index_j3" multiplier="0.66666666666666663" offset="0"/>
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_link4"/><child link="index_tip"/>
    <origin xyz="0.0184 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="medium_j1" type="revolute">
    <parent link="palm"/><child link="medium_link1"/>
    <origin xyz="0.0089999999999999993 0.048000000000000001 0" rpy="1.5707963267948963 0 1.5707963267948963"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="medium_j2" type="revolute">
    <parent link="medium_link1"/><child link="medium_link2"/>
    <origin xyz="0.052600000000000001 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="medium_j3" type="revolute">
    <parent link="medium_link2"/><child link="medium_link3"/>
    <origin xyz="0.032300000000000002 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
    <mimic joint="medium_j2" multiplier="0.66666666666666663" offset="0"/>
  </joint>
  <joint name="medium_tip_joint" type="fixed">
    <parent link="medium_link3"/><child link="medium_tip"/>
    <origin xyz="0.020500000000000001 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="palm"/><child link="ring_link1"/>
    <origin xyz="-0.01 0.044999999999999998 0" rpy="0 0 1.5707963267948963"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="0" velocity="0"/>
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_link1"/><child link="ring_link2"/>
    <origin xyz="0.0050000000000000001 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_link2"/><child link="ring_link3"/>
    <origin xyz="0.049200000000000001 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="ring_j4" type="revolute">
    <parent link="ring_link3"/><child link="ring_link4"/>
    <origin xyz="0.031399999999999997 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
    <mimic joint="ring_j3" multiplier="0.66666666666666663" offset="0"/>
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_link4"/><child link="ring_tip"/>
    <origin xyz="0.020299999999999999 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="palm"/><child link="little_link1"/>
    <origin xyz="-0.028000000000000001 0.025000000000000001 0" rpy="1.5707963267948963 0 -3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.52359877559829882" effort="0" velocity="0"/>
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_link1"/><child link="little_link2"/>
    <origin xyz="0.01 -1.2246467991473532e-18 0.01" rpy="1.5707963267948966 0 3.1415926535897931"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3490658503988659" upper="0.3490658503988659" effort="0" velocity="0"/>
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_link2"/><child link="little_link3"/>
    <origin xyz="3.061616997868383e-19 0.0050000000000000001 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="little_j4" type="revolute">
    <parent link="little_link3"/><child link="little_link4"/>
    <origin xyz="0.039100000000000003 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
  </joint>
  <joint name="little_j5" type="revolute">
    <parent link="little_link4"/><child link="little_link5"/>
    <origin xyz="0.022200000000000001 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="0" velocity="0"/>
    <mimic joint="little_j4" multiplier="0.66666666666666663" offset="0"/>
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_link5"/><child link="little_tip"/>
    <origin xyz="0.0177 0 0" rpy="0 0 0"/>
  </joint>
</robot>
