robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
robot_model_name: fetch
name: ""
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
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
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.3011720827370608, 0.9549323509391943, 0.7444230857900469]
          orientation: [0, 0, 0.6408186639197114, 0.7676922820845316]
    - id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.9825498065193806, 0.1859996712597299]
          position: [-0.1524395434891156, 0.9346346416156269, 0.7944230857900468]
    - header:
        frame_id: base_link
      id: Object1
      primitive_poses:
        - orientation: [0, 0, 0.9335875572184337, 0.3583493728289722]
          position: [0.3806263471218281, 1.470205499584214, 0.7944230857900468]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - header:
        frame_id: base_link
      id: Object2
      primitive_poses:
        - orientation: [0, 0, 0.924488831660689, 0.3812091291334119]
          position: [0.3944784315570518, 1.133607478528437, 0.8444230857900469]
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - id: Object3
      primitive_poses:
        - position: [0.01061896173454108, 0.7035195216745747, 0.8444230857900469]
          orientation: [0, 0, 0.4336526880840162, 0.9010800997233858]
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.2866225495447949, 0.9580435867393725]
          position: [0.4452471348168472, 0.689478845776619, 0.8444230857900469]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.278096896726668, 0.9605530261422307]
          position: [0.09140276405048386, 1.175392847026635, 0.8444230857900469]
      id: Object5
      header:
        frame_id: base_link
    - id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6408186639197114, 0.7676922820845316]
          position: [-0.4737986269139071, 1.713979828928655, 0.2944230857900468]
      header:
        frame_id: base_link
    - id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [-0.6346312188637878, 0.8284670524162638, 0.2944230857900468]
          orientation: [0, 0, 0.6408186639197114, 0.7676922820845316]
    - id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.6408186639197114, 0.7676922820845316]
          position: [1.198836617609497, 1.410184933023324, 0.2944230857900468]
      header:
        frame_id: base_link
    - primitive_poses:
        - orientation: [0, 0, 0.6408186639197114, 0.7676922820845316]
          position: [1.038004025659617, 0.5246721565109336, 0.2944230857900468]
      id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
    - primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6408186639197114, 0.7676922820845316]
          position: [0.2821026993728548, 1.119325992719794, 0.6444230857900468]
      header:
        frame_id: base_link
      id: table_top