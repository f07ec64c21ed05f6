fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: fetch
name: ""
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
          position: [0.507357764523258, 0.7414306378069373, 1.38]
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6294808248628847, 0.4164600710314063, 1.38]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      id: Can2
    - id: Can3
      primitive_poses:
        - position: [0.4209371302422518, 0.3164379284378852, 1.38]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5824886751034836, 0.6903200266285853, 0.78]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      id: Can4
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitive_poses:
        - position: [0.3559975379664057, 0.6025073028883646, 0.78]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
          position: [0.3151051340610549, 0.3884341010554133, 0.78]
    - primitive_poses:
        - orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
          position: [0.4712100965331377, 0.766021440572124, 1.08]
      id: Can7
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
          position: [0.4514721198252682, 0.5375571486426843, 1.08]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3967038476206714, 0.3329235250595865, 1.08]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      id: Can9
    - primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
      id: shelf_bottom
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6219598136452528, 0.78441420305974, 0.7]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitive_poses:
        - position: [0.6219598136452528, 0.78441420305974, 1]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.6219598136452528, 0.78441420305974, 1.3]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      primitives:
        - type: box
          dimensions: [1.2, 1, 0.04]
      id: shelf_middle_top
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.6219598136452528, 0.78441420305974, 1.6]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      id: shelf_top
      primitives:
        - dimensions: [1.2, 1, 0.04]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [1.3, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
          position: [1.035367811377076, 0.5031779546646147, 0.82]
      id: side_left
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.2085518159134292, 1.065650451454865, 0.82]
          orientation: [0, 0, 0.4677218741996944, 0.8838756973665048]
      id: side_right
      primitives:
        - type: box
          dimensions: [1.3, 0.04, 1.64]