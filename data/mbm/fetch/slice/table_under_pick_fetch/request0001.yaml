max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
group_name: arm_with_torso
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, 0, 0.1777406604669828, 0.05, 0, 0, -1.288568262352815, 1.298398673499949, 0.08746008807124406, -0.1414886372967068, 3.075705740545644, 1.157811289364235, -3.141592653589793, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
goal_constraints:
  - joint_constraints:
      - position: 0.3738181040139754
        joint_name: torso_lift_joint
      - position: -1.429190066095889
        joint_name: shoulder_pan_joint
      - joint_name: shoulder_lift_joint
        position: 1.482596382624054
      - joint_name: upperarm_roll_joint
        position: -0.02825264896846598
      - position: -1.315416292635886
        joint_name: elbow_flex_joint
      - position: 2.658743256017151
        joint_name: forearm_roll_joint
      - position: 0.1858965667525922
        joint_name: wrist_flex_joint
      - position: -2.666183980455785
        joint_name: wrist_roll_joint