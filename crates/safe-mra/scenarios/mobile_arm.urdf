<?xml version="1.0"?>
<!-- safe-mra's own mobile manipulator for the built-in mobile_arm scenario: a holonomic base
     (0.70 x 0.55 x 0.30 m) carrying a 6-joint arm with the published kinematics of the
     Universal Robots UR5 (d1 = 0.089159, a2 = 0.425, a3 = 0.39225, d4 = 0.10915,
     d5 = 0.09465, d6 = 0.0823 m; the joint origins of ur_description's ur5 model), with joint
     limits (shoulder lift and elbow +-pi, the rest +-2 pi) and the UR5's 3.15 rad/s rates.
     Collision geometry: the base box, cylinders around the arm's links, a sphere at the flange.
     Written for this project (no meshes, no xacro). -->
<robot name="safe_mra_mobile_arm">
  <link name="base_footprint"/>
  <link name="base_link">
    <collision><origin xyz="0 0 0.15"/><geometry><box size="0.70 0.55 0.30"/></geometry></collision>
  </link>
  <link name="arm_base">
    <collision><origin xyz="0 0 0.03"/><geometry><cylinder radius="0.075" length="0.06"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <collision><origin xyz="0 0.06 0"/><geometry><cylinder radius="0.06" length="0.16"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <collision><origin xyz="0 0 0.2125"/><geometry><cylinder radius="0.055" length="0.425"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <collision><origin xyz="0 0 0.196125"/><geometry><cylinder radius="0.045" length="0.39225"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <collision><origin xyz="0 0.09 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <collision><origin xyz="0 0 0.09"/><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <collision><origin xyz="0 0.06 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0375" length="0.05"/></geometry></collision>
  </link>
  <link name="tool0">
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>

  <joint name="base_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/><origin xyz="0 0 0"/>
  </joint>
  <joint name="arm_mount" type="fixed">
    <parent link="base_link"/><child link="arm_base"/><origin xyz="0.15 0 0.30"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="arm_base"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.089159"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.15" effort="150"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.13585 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.15" effort="150"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.1197 0.425"/><axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.15" effort="150"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.39225" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.2" effort="28"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.093 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.2" effort="28"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.2" effort="28"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/><origin xyz="0 0.0823 0"/>
  </joint>
</robot>
