num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.04025729707231099
      - joint_name: shoulder_pan_joint
        position: 0.2797095286528681
      - joint_name: shoulder_lift_joint
        position: 0.1029589627082746
      - position: 2.101938257980483
        joint_name: upperarm_roll_joint
      - position: 0.5389040868125513
        joint_name: elbow_flex_joint
      - position: 1.050684111226649
        joint_name: forearm_roll_joint
      - position: -1.739361904095361
        joint_name: wrist_flex_joint
      - position: -2.842718603191396
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
allowed_planning_time: 60