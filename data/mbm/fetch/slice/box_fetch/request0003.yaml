planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.2766531079660447
      - position: -0.0871641913687683
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 0.09967302454447724
      - position: -0.1851323304174194
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.394432542530248
      - position: -2.925895708818226
        joint_name: forearm_roll_joint
      - position: -1.073826327562538
        joint_name: wrist_flex_joint
      - position: -2.917204523292172
        joint_name: wrist_roll_joint