planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: arm_with_torso
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.3422087062858719
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.6330241698060138
      - joint_name: shoulder_lift_joint
        position: 0.4297976301125713
      - joint_name: upperarm_roll_joint
        position: -0.8880670851858155
      - joint_name: elbow_flex_joint
        position: 1.121524916598108
      - position: 0.7097722607527207
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -1.089748328790174
      - position: 0.6634938833202043
        joint_name: wrist_roll_joint
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0.05, 0, 0, 0.6593514233548653, 0.6334818594378567, -0.7858667819765093, 1.148231170452395, 0.8233633886812635, -1.299096240611523, 0.6611389615807498, 0.05, 0.05]