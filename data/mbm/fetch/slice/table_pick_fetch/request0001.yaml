allowed_planning_time: 60
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 0.3861498498445005
        joint_name: torso_lift_joint
      - position: 0.7495198662964392
        joint_name: shoulder_pan_joint
      - position: 1.517669523796908
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: 2.447023673108444
      - joint_name: elbow_flex_joint
        position: 1.539420537298841
      - position: -1.510986423980533
        joint_name: forearm_roll_joint
      - joint_name: wrist_flex_joint
        position: -0.4066730485362175
      - position: -1.597305370780135
        joint_name: wrist_roll_joint
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
group_name: arm_with_torso
max_acceleration_scaling_factor: 0