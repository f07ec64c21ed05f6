planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: arm_with_torso
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.0009533862587495557
        joint_name: torso_lift_joint
      - position: -0.6378409970772185
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: -0.6389202670155875
      - position: 2.742728033266289
        joint_name: upperarm_roll_joint
      - position: -0.6885377835298891
        joint_name: elbow_flex_joint
      - joint_name: forearm_roll_joint
        position: -1.093830517867666
      - joint_name: wrist_flex_joint
        position: 0.02231236697146474
      - position: -1.739828220561469
        joint_name: wrist_roll_joint
allowed_planning_time: 60
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]