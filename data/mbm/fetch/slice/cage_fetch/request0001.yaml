workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: arm_with_torso
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.700843516125748e-07
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.1937382712775019
      - position: 0.3573123458617245
        joint_name: shoulder_lift_joint
      - position: 0.8657411677842958
        joint_name: upperarm_roll_joint
      - position: -1.036554743356585
        joint_name: elbow_flex_joint
      - position: -0.8525239685941394
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 1.923056168585155
      - joint_name: wrist_roll_joint
        position: -0.5284443936080681
num_planning_attempts: 2
allowed_planning_time: 60
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood