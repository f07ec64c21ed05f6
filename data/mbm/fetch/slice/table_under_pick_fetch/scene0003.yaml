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
name: ""
robot_model_name: fetch
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
fixed_frame_transforms:
  - header:
      frame_id: base_link
    child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8933334084507234, 0.159041410183183, 0.7322864558281984]
          orientation: [0, 0, 0.07642084276811505, 0.9970756514881962]
      id: Can1
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
    - primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      id: Cube
      primitive_poses:
        - orientation: [0, 0, -0.6288685810771178, 0.7775116126039872]
          position: [0.7199772024873456, 0.6155121877544635, 0.7822864558281983]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, -0.611787786891374, 0.7910219363649499]
          position: [1.343068666967655, 0.2993590872069085, 0.7822864558281983]
      primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      header:
        frame_id: base_link
      id: Object1
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [1.038247201378491, -0.03475544793655838, 0.8322864558281984]
          orientation: [0, 0, -0.05765532016457715, 0.9983365484929018]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - primitive_poses:
        - orientation: [0, 0, -0.01959443323661675, 0.9998080106631151]
          position: [0.6501563654711409, 0.3710151843739827, 0.8322864558281984]
      id: Object3
      primitives:
        - dimensions: [0.02, 0.2, 0.4]
          type: box
      header:
        frame_id: base_link
    - id: Object4
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - position: [0.6971926994508317, -0.1237928466060005, 0.8322864558281984]
          orientation: [0, 0, 0.3970960081811966, 0.9177770754854139]
      header:
        frame_id: base_link
    - id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.5517022107267538, 0.8340411684558577]
          position: [0.9831296591680765, 0.3749094557947423, 0.8322864558281984]
    - primitive_poses:
        - position: [1.409650372153814, 1.077806000397604, 0.2822864558281983]
          orientation: [0, 0, 0.07642084276811505, 0.9970756514881962]
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      id: table_leg_left_front
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.5201626335307137, 0.9406507495350724, 0.2822864558281983]
          orientation: [0, 0, 0.07642084276811505, 0.9970756514881962]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      primitive_poses:
        - position: [1.668721401560818, -0.6023375058904734, 0.2822864558281983]
          orientation: [0, 0, 0.07642084276811505, 0.9970756514881962]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.07642084276811505, 0.9970756514881962]
          position: [0.7792336629377177, -0.739492756753005, 0.2822864558281983]
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      header:
        frame_id: base_link
      id: table_top
      primitive_poses:
        - orientation: [0, 0, 0.07642084276811505, 0.9970756514881962]
          position: [1.094442017545766, 0.1691566218222995, 0.6322864558281983]