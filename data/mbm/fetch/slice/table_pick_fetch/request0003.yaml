num_planning_attempts: 2
group_name: arm_with_torso
goal_constraints:
  - joint_constraints:
      - joint_name: torso_lift_joint
        position: 1.083770097038962e-07
      - position: -1.599361162971151
        joint_name: shoulder_pan_joint
      - position: -0.9858554728400074
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -2.185787940614037
      - joint_name: elbow_flex_joint
        position: -1.869805251346394
      - joint_name: forearm_roll_joint
        position: -2.76503733537187
      - joint_name: wrist_flex_joint
        position: -0.8491274877082409
      - position: -0.7471041986133388
        joint_name: wrist_roll_joint
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""