allowed_planning_time: 60
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.2648429057670457
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.7034053799790407
      - joint_name: shoulder_lift_joint
        position: 0.05163397520812484
      - position: -1.368395235672263
        joint_name: upperarm_roll_joint
      - joint_name: elbow_flex_joint
        position: 0.4884943228720083
      - position: -1.214596902954162
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: 0.1676983696023831
      - position: 2.642464526020955
        joint_name: wrist_roll_joint
group_name: arm_with_torso