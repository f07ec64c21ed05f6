start_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
goal_constraints:
  - joint_constraints:
      - position: 0.350968680702927
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 1.493108656886787
      - position: -1.095574788290469
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -0.9068630882863631
      - joint_name: elbow_flex_joint
        position: 1.311002235779742
      - joint_name: forearm_roll_joint
        position: -1.10013642719195
      - joint_name: wrist_flex_joint
        position: -0.3468163949235007
      - joint_name: wrist_roll_joint
        position: 1.456828390358841
planner_id: BKPIECE_BOOKSHELF_SMALL
group_name: arm_with_torso
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0