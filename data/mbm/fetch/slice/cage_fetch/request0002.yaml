start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
group_name: arm_with_torso
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 4.947588259575003e-05
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: -0.05246961027241471
      - position: 0.2710645551091708
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -0.7855858336379545
      - joint_name: elbow_flex_joint
        position: -0.9855637241255724
      - position: 0.8558164247283285
        joint_name: forearm_roll_joint
      - position: 1.994532765947687
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 0.363401840640692
planner_id: BKPIECEGood