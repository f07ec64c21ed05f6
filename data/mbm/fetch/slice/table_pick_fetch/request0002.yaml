goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.0007148258076682815
      - position: 0.7743693386701728
        joint_name: shoulder_pan_joint
      - position: -0.02651820837468954
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -1.668561454170391
      - position: -1.209033518291573
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -0.05814631135103943
      - joint_name: wrist_flex_joint
        position: 0.5950335806165405
      - position: 1.716247179567165
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
group_name: arm_with_torso
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60