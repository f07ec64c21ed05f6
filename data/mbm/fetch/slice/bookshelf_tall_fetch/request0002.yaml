num_planning_attempts: 2
start_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0.1, 0.05, 0, 0, 1.32, 1.4, -0.2, 1.72, 0, 1.66, 0, 0.05, 0.05]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.1249591010338057
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.3387794579281188
      - joint_name: shoulder_lift_joint
        position: -0.5132867345019908
      - joint_name: upperarm_roll_joint
        position: -1.467049760868533
      - position: 1.102400952284895
        joint_name: elbow_flex_joint
      - position: -2.068863819260365
        joint_name: forearm_roll_joint
      - position: -0.135358608380882
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 3.141592653589793
planner_id: BKPIECE_BOOKSHELF_SMALL
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: arm_with_torso
max_velocity_scaling_factor: 0