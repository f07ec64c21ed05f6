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
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - dimensions: [0.12, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4414996255224796, -0.7067718075944094, 0.8780165696272895]
          orientation: [0, 0, -0.4988793143478986, 0.8666714658483747]
    - primitive_poses:
        - orientation: [0, 0, 0.09281865853499886, 0.9956830301997536]
          position: [0.7100610160150297, -0.3654752229366985, 0.9280165696272894]
      id: Cube
      header:
        frame_id: base_link
      primitives:
        - dimensions: [0.25, 0.25, 0.25]
          type: box
    - header:
        frame_id: base_link
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.7020901523711905, 0.7120880689517263]
          position: [0.7630997183275231, -1.104452271696627, 0.9280165696272894]
      id: Object1
    - primitive_poses:
        - position: [0.3814081854934192, -0.858568464612302, 0.9780165696272894]
          orientation: [0, 0, -0.243271886050847, 0.9699581379921836]
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
      id: Object2
    - primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      header:
        frame_id: base_link
      id: Object3
      primitive_poses:
        - position: [0.4785026098599588, -0.3320459649058186, 0.9780165696272894]
          orientation: [0, 0, 0.07967421890588061, 0.9968209562613226]
    - primitives:
        - type: box
          dimensions: [0.2, 0.05, 0.35]
      id: Object4
      primitive_poses:
        - position: [0.08686923742954092, -0.6074962302160435, 0.9780165696272894]
          orientation: [0, 0, -0.5889417395571592, 0.8081754929514922]
      header:
        frame_id: base_link
    - id: Object5
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.5547283984269405, 0.8320314921796419]
          position: [0.7642550559075445, -0.7699977677706002, 0.9780165696272894]
    - primitive_poses:
        - position: [1.469505091694219, -0.8052230407249491, 0.4280165696272894]
          orientation: [0, 0, -0.4988793143478986, 0.8666714658483747]
      id: table_leg_left_back
      header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      header:
        frame_id: base_link
      primitive_poses:
        - orientation: [0, 0, -0.4988793143478986, 0.8666714658483747]
          position: [1.017490118205832, -0.02696700075976341, 0.4280165696272894]
      id: table_leg_left_front
    - primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      header:
        frame_id: base_link
      primitive_poses:
        - position: [-0.0005340949066874601, -1.659029101758569, 0.4280165696272894]
          orientation: [0, 0, -0.4988793143478986, 0.8666714658483747]
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [-0.4525490683950745, -0.8807730617933832, 0.4280165696272894]
          orientation: [0, 0, -0.4988793143478986, 0.8666714658483747]
    - id: table_top
      primitives:
        - dimensions: [1.2, 2, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4988793143478986, 0.8666714658483747]
          position: [0.5084780116495723, -0.8429980512591663, 0.7780165696272894]
      header:
        frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link
fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]