planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.3019461070983919
        joint_name: torso_lift_joint
      - joint_name: shoulder_pan_joint
        position: 0.3358892879374347
      - position: 1.446461885061112
        joint_name: shoulder_lift_joint
      - joint_name: upperarm_roll_joint
        position: -2.307764734378201
      - joint_name: elbow_flex_joint
        position: 1.580678976448409
      - position: 1.225061845273497
        joint_name: forearm_roll_joint
      - position: -0.359465943673845
        joint_name: wrist_flex_joint
      - joint_name: wrist_roll_joint
        position: 1.838529061338966
group_name: arm_with_torso
start_state:
  joint_state:
    position: [0, 0, 0.1892229534139506, 0.05, 0, 0, -0.2612134172325766, 1.230666796698833, -0.9220715508662224, -0.04705651336600673, -2.31938722470024, 1.199103349279555, 3.141592503268526, 0.05, 0.05]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]