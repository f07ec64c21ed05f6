num_planning_attempts: 2
allowed_planning_time: 60
group_name: arm_with_torso
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.1151567952101518
        joint_name: torso_lift_joint
      - position: 1.018063276242154
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.3815725720802892
      - joint_name: upperarm_roll_joint
        position: 2.289955812581038
      - position: 0.4047858616378505
        joint_name: elbow_flex_joint
      - position: 0.01548120653316829
        joint_name: forearm_roll_joint
      - position: 0.151376255371366
        joint_name: wrist_flex_joint
      - position: -2.391381932612802
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]