name: ""
robot_state:
  joint_state:
    header:
      frame_id: base_link
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: fetch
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
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6110942311149021, 0.7915578568229151]
          position: [0.1926113679953222, -0.7865287947819345, 0.7304037623333069]
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.583907899897395, -0.6217836637931027, 0.7804037623333069]
          orientation: [0, 0, -0.3066297601695775, 0.9518288660144466]
      id: Cube
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
      header:
        frame_id: base_link
    - primitives:
        - type: cylinder
          dimensions: [0.35, 0.05]
      primitive_poses:
        - position: [0.4467909261783763, -1.237676882557974, 0.7804037623333069]
          orientation: [0, 0, -0.2688923026659141, 0.963170249523428]
      header:
        frame_id: base_link
      id: Object1
    - primitive_poses:
        - orientation: [0, 0, -0.09774395470286727, 0.9952115952494947]
          position: [-0.002430015800374941, -0.9389782436819959, 0.8304037623333069]
      header:
        frame_id: base_link
      id: Object2
      primitives:
        - dimensions: [0.2, 0.02, 0.4]
          type: box
    - primitive_poses:
        - position: [0.3746682871027621, -0.4746564202112259, 0.8304037623333069]
          orientation: [0, 0, -0.8122472990186891, 0.5833132308090089]
      id: Object3
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Object4
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      primitive_poses:
        - position: [-0.01003341349663395, -0.6829671425448539, 0.8304037623333069]
          orientation: [0, 0, -0.7658539645989675, 0.643014544865078]
    - primitive_poses:
        - position: [0.5578502741630489, -0.9040898653691631, 0.8304037623333069]
          orientation: [0, 0, -0.6851458157793844, 0.7284059384162118]
      header:
        frame_id: base_link
      id: Object5
      primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
    - primitive_poses:
        - position: [1.2219207099593, -1.166281449847319, 0.2804037623333068]
          orientation: [0, 0, -0.6110942311149021, 0.7915578568229151]
      header:
        frame_id: base_link
      id: table_leg_left_back
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
    - header:
        frame_id: base_link
      id: table_leg_left_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6110942311149021, 0.7915578568229151]
          position: [0.994105796702744, -0.2955918580306323, 0.2804037623333068]
    - primitive_poses:
        - position: [-0.4227151856944409, -1.596598508220813, 0.2804037623333068]
          orientation: [0, 0, -0.6110942311149021, 0.7915578568229151]
      header:
        frame_id: base_link
      id: table_leg_right_back
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - id: table_leg_right_front
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.6110942311149021, 0.7915578568229151]
          position: [-0.6505300989509968, -0.7259089164041266, 0.2804037623333068]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_top
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      primitive_poses:
        - position: [0.2856953055041517, -0.9460951831257227, 0.6304037623333069]
          orientation: [0, 0, -0.6110942311149021, 0.7915578568229151]