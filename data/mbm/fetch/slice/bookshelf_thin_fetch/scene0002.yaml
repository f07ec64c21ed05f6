fixed_frame_transforms:
  - child_frame_id: base_link
    header:
      frame_id: base_link
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
          position: [0.7434641581822213, -0.8766473924323177, 0.44]
      header:
        frame_id: base_link
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6401733469011985, -0.5946819159493164, 1.44]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
      header:
        frame_id: base_link
    - id: Can2
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.4930572129768772, -0.6413635077128612, 0.44]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      header:
        frame_id: base_link
      primitive_poses:
        - position: [0.2219213173476891, -1.042138758563249, 0.6899999999999999]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.05219622579628527, -0.8143785112852856, 0.6899999999999999]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
      header:
        frame_id: base_link
      id: Can4
    - header:
        frame_id: base_link
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6091073630900724, -0.919280303533532, 0.9399999999999999]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6668668774057041, -0.5862117607018976, 0.9399999999999999]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.239547767895797, -1.036545689014872, 1.19]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1256967476999845, -0.8377010474775498, 1.19]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6197201024576713, -0.9159127628468932, 1.44]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.08399987180390968, -1.349038170044442, 0.82]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8691653870528551, -1.046588191852153, 0.82]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2654698587192834, -0.7771390147303835, 0.82]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6876954001374813, -0.4746890365380939, 0.82]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3018477641667859, -0.9118636032912681, 0.35]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3018477641667859, -0.9118636032912681, 0.85]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3018477641667859, -0.9118636032912681, 0.6]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3018477641667859, -0.9118636032912681, 1.1]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3018477641667859, -0.9118636032912681, 1.35]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3018477641667859, -0.9118636032912681, 1.6]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
    - header:
        frame_id: base_link
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.3018477641667859, -0.9118636032912681, 0.9]
          orientation: [0, 0, -0.5905717660910104, 0.8069851232186036]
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
robot_model_name: fetch
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [l_wheel_joint, r_wheel_joint, torso_lift_joint, bellows_joint, head_pan_joint, head_tilt_joint, shoulder_pan_joint, shoulder_lift_joint, upperarm_roll_joint, elbow_flex_joint, forearm_roll_joint, wrist_flex_joint, wrist_roll_joint, l_gripper_finger_joint, r_gripper_finger_joint]
    header:
      frame_id: base_link