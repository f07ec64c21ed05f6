name: ""
robot_model_name: fetch
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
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
world:
  collision_objects:
    - header:
        frame_id: base_link
      primitives:
        - type: cylinder
          dimensions: [0.12, 0.03]
      primitive_poses:
        - position: [0.799304825129682, -0.1535308808765802, 0.7435619955135427]
          orientation: [0, 0, -0.07729002320614273, 0.9970086520751933]
      id: Can1
    - primitives:
        - type: box
          dimensions: [0.25, 0.25, 0.25]
      id: Cube
      primitive_poses:
        - orientation: [0, 0, 0.4923209650325757, 0.8704137334563335]
          position: [0.7331202086806917, 0.3272678038509895, 0.7935619955135427]
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: Object1
      primitive_poses:
        - position: [1.40335350738057, -0.1565357236509339, 0.7935619955135427]
          orientation: [0, 0, -0.7256188304698571, 0.6880968775307419]
      primitives:
        - dimensions: [0.35, 0.05]
          type: cylinder
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.8877794527654735, -0.4322328983379572, 0.8435619955135427]
          orientation: [0, 0, 0.3695970681740316, 0.929192126095115]
      id: Object2
      primitives:
        - type: box
          dimensions: [0.2, 0.02, 0.4]
    - header:
        frame_id: base_link
      primitives:
        - type: box
          dimensions: [0.02, 0.2, 0.4]
      primitive_poses:
        - orientation: [0, 0, 0.6195776606617587, 0.7849353619304601]
          position: [0.7260728736922417, 0.03794497097222482, 0.8435619955135427]
      id: Object3
    - header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4833863485425186, -0.2850744130645422, 0.8435619955135427]
          orientation: [0, 0, 0.5691834927357894, 0.8222105275396853]
      primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object4
    - primitives:
        - dimensions: [0.2, 0.05, 0.35]
          type: box
      id: Object5
      primitive_poses:
        - orientation: [0, 0, -0.4008824773963208, 0.9161294882911412]
          position: [1.09686751632731, 0.01307556847492952, 0.8435619955135427]
      header:
        frame_id: base_link
    - id: table_leg_left_back
      primitive_poses:
        - orientation: [0, 0, -0.07729002320614274, 0.9970086520751933]
          position: [1.580554127136914, 0.5932659467405201, 0.2935619955135426]
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [0.691306872973885, 0.7319718260806304, 0.2935619955135426]
          orientation: [0, 0, -0.07729002320614274, 0.9970086520751933]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_left_front
      header:
        frame_id: base_link
    - primitive_poses:
        - position: [1.318554132827817, -1.086423311122979, 0.2935619955135426]
          orientation: [0, 0, -0.07729002320614274, 0.9970086520751933]
      primitives:
        - type: box
          dimensions: [0.05, 0.05, 0.7]
      id: table_leg_right_back
      header:
        frame_id: base_link
    - header:
        frame_id: base_link
      id: table_leg_right_front
      primitives:
        - dimensions: [0.05, 0.05, 0.7]
          type: box
      primitive_poses:
        - position: [0.4293068786647881, -0.9477174317828688, 0.2935619955135426]
          orientation: [0, 0, -0.07729002320614274, 0.9970086520751933]
    - primitive_poses:
        - position: [1.004930502900851, -0.1772257425211744, 0.6435619955135427]
          orientation: [0, 0, -0.07729002320614274, 0.9970086520751933]
      primitives:
        - type: box
          dimensions: [1.2, 2, 0.04]
      id: table_top
      header:
        frame_id: base_link
robot_state:
  joint_state:
    header:
      frame_id: base_link
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]