robot_model_name: fetch
world:
  collision_objects:
    - header:
        frame_id: base_link
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.009201099257483, -0.5519799541215183, 0.44]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6944246747152333, -0.4270638988957573, 1.44]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8281529889958099, -0.3119925439211177, 0.44]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4618653564518868, -1.022954750218523, 0.6899999999999999]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1939760276970175, -0.8576930010228262, 0.6899999999999999]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7805469324920992, -0.7487336852355244, 0.9399999999999999]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7423849711536217, -0.3857947306882558, 0.9399999999999999]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6519929667442409, -0.859352585245977, 1.19]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1832407687463589, -0.8669305420783731, 1.19]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8445837519237108, -0.6936308925329907, 1.44]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.458185311394948, -1.289972572249817, 0.82]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.216188323024398, -0.6377215206134978, 0.82]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.06683468041315663, -0.8351707652721467, 0.82]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8248376920426066, -0.1829197136358279, 0.82]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6415115017187774, -0.7364461429428223, 0.35]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6415115017187774, -0.7364461429428223, 0.85]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6415115017187774, -0.7364461429428223, 0.6]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6415115017187774, -0.7364461429428223, 1.1]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6415115017187774, -0.7364461429428223, 1.35]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6415115017187774, -0.7364461429428223, 1.6]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6415115017187774, -0.7364461429428223, 0.9]
          orientation: [0, 0, -0.4169825825880987, 0.9089144766248139]
fixed_frame_transforms:
  - child_frame_id: base_link
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    header:
      frame_id: base_link
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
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
name: ""