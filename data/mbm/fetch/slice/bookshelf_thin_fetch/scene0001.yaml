world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1719686071986568, 1.112550510941214, 0.44]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.0270864805511413, 0.7862619852019943, 1.44]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1119851100940115, 0.7995321324882012, 0.44]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4003655538656448, 1.023091368253689, 0.6899999999999999]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5179755409824482, 0.7010656358049052, 0.6899999999999999]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.07102722030207161, 1.096772787807117, 0.9399999999999999]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.08586021912332086, 0.7954486607892605, 0.9399999999999999]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4712687975785986, 1.012008780793716, 1.19]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3901152241486722, 0.7210509435251966, 1.19]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.3033793040530451, 1.133090763612316, 1.44]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6649410338724715, 1.184165096137599, 0.82]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3230625911904318, 1.338595782409991, 0.82]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5722826221090361, 0.5913629210998566, 0.82]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.4157210029538672, 0.7457936073722489, 0.82]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1246100154593021, 0.9649793517549238, 0.35]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1246100154593021, 0.9649793517549238, 0.85]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1246100154593021, 0.9649793517549238, 0.6]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1246100154593021, 0.9649793517549238, 1.1]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1246100154593021, 0.9649793517549238, 1.35]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1246100154593021, 0.9649793517549238, 1.6]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.1246100154593021, 0.9649793517549238, 0.9]
          orientation: [0, 0, 0.6502189299488318, 0.7597468941273773]
robot_model_name: fetch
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: base_link
    header:
      frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]