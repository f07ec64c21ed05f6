start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
num_planning_attempts: 2
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 0.3752325519713152
      - position: -0.1500964737262421
        joint_name: shoulder_pan_joint
      - position: -0.1897613674680806
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -3.029927236393545
      - joint_name: elbow_flex_joint
        position: -0.9617189594290242
      - position: -0.1441345345858293
        joint_name: forearm_roll_joint
      - position: -0.8052486339340611
        joint_name: wrist_flex_joint
      - position: -3.141592653589793
        joint_name: wrist_roll_joint
allowed_planning_time: 60