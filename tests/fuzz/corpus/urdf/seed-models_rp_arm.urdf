<?xml version="1.0"?>
<!-- The revolute-prismatic arm of the HIC paper, section IV-A (Fig. 11), as the hand-derived
     model src/model/revolute_prismatic_arm.h states it: joint 1 turns link 1 about z, joint 2
     extends link 2 along link 1's x axis, and the point mass m2 sits at link 2's origin (the
     tool point). Parameters are those of scenarios/peg_in_hole.json (the paper gives none):
     I1 = 2 kg m^2 (link 1 about joint 1), m2 = 5 kg. Link 1's mass is 0: the hand-derived model
     has none, and on the joint-1 axis it would add nothing to D or g anyway. Gravity is the
     scenario's (along -y for this arm). Effort limits are peg_in_hole's torque_limit. The
     prismatic limits are wide enough never to bind in that task. docs/serial-chain.md. -->
<robot name="rp_arm">
  <link name="base"/>
  <joint name="q1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="400" velocity="10"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="2.0"/>
    </inertial>
  </link>
  <joint name="q2" type="prismatic">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.05" upper="2.0" effort="200" velocity="5"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
</robot>
