num_planning_attempts: 2
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.1488095616737443
      - joint_name: shoulder_pan_joint
        position: -0.5801420431913124
      - position: -0.06885601322093829
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -1.618868588339839
      - position: -1.251465116929319
        joint_name: elbow_flex_joint
      - position: 0.0007902757913441287
        joint_name: forearm_roll_joint
      - position: 0.3420466790185991
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 1.643892608606233
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
group_name: arm_with_torso
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]