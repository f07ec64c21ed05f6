robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: fetch
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.3444621231658079, 0.7029819076379648, 0.7984669621486253]
          orientation: [0, 0, 0.4966790222940755, 0.8679342998251661]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
    - header:
        frame_id: base_link
      id: Cube
      primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      primitive_poses:
        - position: [-0.01260014023733569, 0.852475431189621, 0.8484669621486253]
          orientation: [0, 0, 0.2514099244310241, 0.9678807002402656]
    - header:
        frame_id: base_link
      id: Object1
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.6518622224657773, 1.117430683702668, 0.8484669621486253]
          orientation: [0, 0, 0.168318681341508, 0.985732631858891]
    - header:
        frame_id: base_link
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      primitive_poses:
        - position: [0.6790729096214647, 0.7594098427226018, 0.8984669621486253]
          orientation: [0, 0, -0.1166228298102158, 0.9931762761801439]
    - header:
        frame_id: base_link
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - position: [0.07853141962372651, 0.6666799557109021, 0.8984669621486253]
          orientation: [0, 0, 0.1783025534953338, 0.9839757107861167]
    - header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.5224383424595327, 0.4230563895796356, 0.8984669621486253]
          orientation: [0, 0, 0.7212215305342637, 0.6927044852560248]
    - header:
        frame_id: base_link
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [0.3135542603388565, 1.019782254602369, 0.8984669621486253]
          orientation: [0, 0, 0.6512549303125986, 0.7588590223114781]
    - header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.02838994170364926, 1.708092887078805, 0.3484669621486253]
          orientation: [0, 0, 0.4966790222940755, 0.8679342998251661]
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [-0.4843478495670516, 0.9321403200640235, 0.3484669621486253]
          orientation: [0, 0, 0.4966790222940755, 0.8679342998251661]
    - header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [1.437298240435383, 0.8468390611146008, 0.3484669621486253]
          orientation: [0, 0, 0.4966790222940755, 0.8679342998251661]
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - position: [0.9813403325719803, 0.07088649409981922, 0.3484669621486253]
          orientation: [0, 0, 0.4966790222940755, 0.8679342998251661]
    - header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.4764751954341656, 0.8894896905893123, 0.6984669621486252]
          orientation: [0, 0, 0.4966790222940755, 0.8679342998251661]
name: ""
allowed_collision_matrix:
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
  entry_names: [base_link, bellows_link, bellows_link2, elbow_flex_link, estop_link, forearm_roll_link, gripper_link, head_pan_link, head_tilt_link, l_gripper_finger_link, l_wheel_link, laser_link, r_gripper_finger_link, r_wheel_link, shoulder_lift_link, shoulder_pan_link, torso_fixed_link, torso_lift_link, upperarm_roll_link, wrist_flex_link, wrist_roll_link]