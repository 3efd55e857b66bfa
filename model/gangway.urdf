<?xml version="1.0"?>
<!--
  gangway.urdf: the mechanism of the motion-compensated gangway, the single source of
  links, joints, masses and inertias. Spec: ../shared/seeds/000_fc3de8abb60f742c.txt.

  Frames (right-handed, z up, metres, radians):
    vessel     vessel reference point at the waterline; x forward, y port, z up.
    tower      on deck where the gangway stands (joint "mount").
    king       at the centre of the slew bearing (the spec's gangway origin, section 3.1.2).
    boom       at the luff pivot; x along the boom, z normal to the walkway.
    telescope  at the telescope's inner end (Table 3.2).
  Parked (all joints 0): boom horizontal, telescope retracted, boom along the vessel's x
  (section 2.1.1, fig. 2.5).

  Joint origins are the DH lengths of Table 2.1 and the body placements of Table 3.2:
    luff pivot       (L2, 0, L1) = (0.040, 0, 2.187)       in king
    telescope origin (0.2, 0, L4) = (0.200, 0, 0.290)      in boom
    tip (TCP)        (L3 - 0.2, 0, 0) = (19.760, 0, 0)     in telescope
  so the tip is at (L2 + L3 + d, 0, L1 + L4) in king when parked (eq. 2.14-2.17).
  Luff cylinder anchors (Table 2.3, fig. 2.7), from the luff pivot:
    king side (+l1, -l2) = (+1.060, -1.844)  ->  (1.100, 0, 0.343) in king
    boom side (+l4, -l3) = (+3.645, -0.215)  ->  (3.645, 0, -0.215) in boom
  which gives a = 2126.95 mm, b = 3651.34 mm and the angle of eq. 2.29.

  Inertials: Table 3.1 (mass, centre of mass from the body origin, principal inertias at
  the centre of mass, body axes). The vessel and tower are not in the spec: their
  values are plausible placeholders (the vessel's motion is prescribed).
  Limits: slew +-100 deg (appendix B), luff +-15 deg (extreme amplitude, appendix B),
  telescope 0-10 m. Effort and velocity are the sizing figures of Table 3.4, informative.
-->
<robot name="gangway">
  <material name="hull"><color rgba="0.20 0.24 0.32 1.0"/></material>
  <material name="yellow"><color rgba="0.95 0.70 0.10 1.0"/></material>
  <material name="grey"><color rgba="0.55 0.57 0.60 1.0"/></material>
  <material name="orange"><color rgba="0.95 0.45 0.10 1.0"/></material>

  <link name="vessel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.0e6"/>
      <inertia ixx="1.77e8" ixy="0" ixz="0" iyy="2.70e9" iyz="0" izz="2.80e9"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/vessel.obj"/></geometry>
      <material name="hull"/>
    </visual>
  </link>

  <joint name="mount" type="fixed">
    <origin xyz="10.0 0 4.0" rpy="0 0 0"/>
    <parent link="vessel"/>
    <child link="tower"/>
  </joint>

  <link name="tower">
    <inertial>
      <origin xyz="0 0 10.0" rpy="0 0 0"/>
      <mass value="60000"/>
      <inertia ixx="2.07e6" ixy="0" ixz="0" iyy="2.07e6" iyz="0" izz="1.35e5"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/tower.obj"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="slew" type="revolute">
    <origin xyz="0 0 20.0" rpy="0 0 0"/>
    <parent link="tower"/>
    <child link="king"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="1.3e6" velocity="0.113"/>
  </joint>

  <link name="king">
    <inertial>
      <origin xyz="0.16 0.319 1.354" rpy="0 0 0"/>
      <mass value="11999"/>
      <inertia ixx="14728" ixy="0" ixz="0" iyy="21407" iyz="0" izz="20405"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/king.obj"/></geometry>
      <material name="yellow"/>
    </visual>
  </link>

  <joint name="luff" type="revolute">
    <origin xyz="0.040 0 2.187" rpy="0 0 0"/>
    <parent link="king"/>
    <child link="boom"/>
    <!-- about -y, so that a positive boom angle lifts the tip (eq. 2.15, 2.18) -->
    <axis xyz="0 -1 0"/>
    <limit lower="-0.2617993877991494" upper="0.2617993877991494" effort="2.4e6" velocity="0.106"/>
  </joint>

  <link name="boom">
    <inertial>
      <origin xyz="9.953 0.048 0.089" rpy="0 0 0"/>
      <mass value="4114"/>
      <inertia ixx="2365" ixy="0" ixz="0" iyy="156321" iyz="0" izz="157457"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/boom.obj"/></geometry>
      <material name="yellow"/>
    </visual>
  </link>

  <joint name="telescope" type="prismatic">
    <origin xyz="0.200 0 0.290" rpy="0 0 0"/>
    <parent link="boom"/>
    <child link="telescope"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="10.0" effort="2.3e4" velocity="2.15"/>
  </joint>

  <link name="telescope">
    <inertial>
      <origin xyz="10.852 0 0.12" rpy="0 0 0"/>
      <mass value="2911"/>
      <inertia ixx="1142" ixy="0" ixz="0" iyy="105726" iyz="0" izz="106386"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/telescope.obj"/></geometry>
      <material name="grey"/>
    </visual>
  </link>

  <joint name="tip" type="fixed">
    <origin xyz="19.760 0 0" rpy="0 0 0"/>
    <parent link="telescope"/>
    <child link="tip"/>
  </joint>
  <link name="tip"/>

  <joint name="luff_cylinder_king_anchor" type="fixed">
    <origin xyz="1.100 0 0.343" rpy="0 0 0"/>
    <parent link="king"/>
    <child link="luff_cylinder_king_anchor"/>
  </joint>
  <link name="luff_cylinder_king_anchor"/>

  <joint name="luff_cylinder_boom_anchor" type="fixed">
    <origin xyz="3.645 0 -0.215" rpy="0 0 0"/>
    <parent link="boom"/>
    <child link="luff_cylinder_boom_anchor"/>
  </joint>
  <link name="luff_cylinder_boom_anchor"/>
</robot>
