world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitive_poses:
        - position: [0.7845439636546826, -0.08516469182885672, 0.4924016301871181]
          orientation: [0, 0, -0.2008053016126604, 0.9796311708210639]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.2008053016126604, 0.9796311708210639]
          position: [0.7121868579111469, -0.2542463152870802, 0.382401630187118]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - header:
        frame_id: base_link
      id: side_back
      primitive_poses:
        - position: [1.033960919502121, -0.3919469081952013, 0.7424016301871181]
          orientation: [0, 0, -0.2008053016126604, 0.9796311708210639]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - position: [0.8041223040799966, -0.2935893418322577, 1.292401630187118]
          orientation: [0.07689055554121013, 0.3751115351287551, -0.1855009747260526, 0.9049688210416961]
      id: side_cap
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: side_front
      primitive_poses:
        - orientation: [0, 0, -0.2008053016126604, 0.9796311708210639]
          position: [0.390412796320173, -0.116545722378959, 0.642401630187118]
      primitives:
        - dimensions: [0.04, 0.7, 0.6]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      header:
        frame_id: base_link
      id: side_left
      primitive_poses:
        - position: [0.5744862650030257, -0.5760203768780542, 0.7424016301871181]
          orientation: [0, 0, -0.2008053016126604, 0.9796311708210639]
    - id: side_right
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.8498874508192681, 0.06752774630389369, 0.7424016301871181]
          orientation: [0, 0, -0.2008053016126604, 0.9796311708210639]
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    header:
      frame_id: base_link
robot_model_name: fetch
name: ""
allowed_collision_matrix:
  entry_names: [base_link, bellows_link, bellows_link2, elbow_flex_link, estop_link, forearm_roll_link, gripper_link, head_pan_link, head_tilt_link, l_gripper_finger_link, l_wheel_link, laser_link, r_gripper_finger_link, r_wheel_link, shoulder_lift_link, shoulder_pan_link, torso_fixed_link, torso_lift_link, upperarm_roll_link, wrist_flex_link, wrist_roll_link]
  entry_values:
    - [false, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, false, true, true, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [true, true, false, false, true, false, false, true, true, false, true, true, false, true, true, true, true, true, true, false, false]
    - [false, true, false, false, true, true, true, false, false, true, true, false, true, true, true, true, false, false, true, true, true]
    - [true, true, true, true, false, true, false, true, true, false, true, true, true, true, true, true, true, true, true, false, true]
    - [false, false, false, true, true, false, true, false, false, true, true, false, true, false, true, true, false, false, true, true, true]
    - [false, false, false, true, false, true, false, false, false, true, false, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, false, true, false, false, false, true, false, true, true, false, true, true, true, true, true, false, false, false]
    - [true, true, true, false, true, false, false, true, false, false, true, true, false, true, true, true, true, true, false, false, false]
    - [false, false, false, true, false, true, true, false, false, false, true, false, true, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, false, true, true, true, true, true, true, true, true, true, true]
    - [true, true, true, false, true, false, false, true, true, false, true, false, true, true, true, true, true, true, true, false, false]
    - [false, false, false, true, true, true, true, false, false, true, true, true, false, false, false, false, false, false, true, true, true]
    - [true, true, true, true, true, false, false, true, true, false, true, true, false, false, true, true, true, true, true, false, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, false, true, true, false, true, true, true]
    - [true, true, true, true, true, true, false, true, true, false, true, true, false, true, true, false, true, true, false, true, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, true, true, false, true, false, false, false]
    - [true, true, true, false, true, false, false, true, true, false, true, true, false, true, false, true, true, false, false, false, false]
    - [true, true, true, true, true, true, true, false, false, true, true, true, true, true, true, false, false, false, false, true, true]
    - [false, false, false, true, false, true, true, false, false, true, true, false, true, false, true, true, false, false, true, false, true]
    - [false, false, false, true, true, true, true, false, false, true, true, false, true, true, true, false, false, false, true, true, false]
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]