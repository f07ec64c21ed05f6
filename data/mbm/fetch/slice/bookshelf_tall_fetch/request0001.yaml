max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: arm_with_torso
planner_id: BKPIECE_BOOKSHELF_SMALL
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.384117776006457
      - position: 0.3882041343329559
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -1.189695002585502
      - joint_name: upperarm_roll_joint
        position: 0.03501911552337254
      - joint_name: elbow_flex_joint
        position: 1.405284787306946
      - joint_name: forearm_roll_joint
        position: 0.2460225100745011
      - position: -0.2142882638356241
        joint_name: wrist_flex_joint
      - position: -0.2496231854099417
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2