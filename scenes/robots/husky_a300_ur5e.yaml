# Husky A300 with a centre-mounted UR5e: the DeltaSeek paper's robot.
# Sources: ../shared/reference/deltaseek/clearpath/robot.yaml (camera on tool0 at
# xyz [0, 0, 0.035], rpy [0, -pi/2, 0]); Universal Robots' published UR5e DH
# values; the model as docs/model.md sections 3, 4 and 8 write it.
schema_version: 1
name: husky_a300_ur5e

platform:
  # Nav2 footprint half extents of the A300. Obstacles are inflated by the radius
  # computed from them, hypot(0.495, 0.349) = 0.6056616 m (the paper prints 0.606);
  footprint_half_extents: [0.495, 0.349]
  # `circumscribed_radius: R` here would inflate by a larger R instead.

camera:
  # Paper mode: both cameras share these intrinsics.
  hfov: 1.25        # rad (71.62 deg)
  aspect: 1.3333333333333333   # 4:3
  near: 0.3         # m, along the optical axis
  far: 5.0          # m, axial depth cutoff (not a range)
  presets:
    # Intel RealSense D455 depth: 87 x 58 deg, 0.4-6 m. A named alternative.
    d455: {hfov_deg: 87.0, vfov_deg: 58.0, near: 0.4, far: 6.0}

chassis_camera:
  # Fixed on the platform front, pitched 0.17 rad down (rpy pitch > 0 looks down).
  # 0.417526 m is what the authors' kinematics give; the paper rounds to 0.418.
  mount: {xyz: [0.460, 0.0, 0.417526], rpy: [0.0, 0.17, 0.0]}

arm:
  model: ur5e
  dh:
    d: [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
    a: [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
    alpha: [1.5707963267948966, 0.0, 0.0, 1.5707963267948966, -1.5707963267948966, 0.0]
  # Arm base (ROS base_link) on the platform centre mount. The paper does not
  # publish x, y: (0.250, 0.010) was fitted to the authors' wrist results.
  base_mount: {xyz: [0.250, 0.010, 0.425], rpy: [0.0, 0.0, 0.0]}
  # UR's ROS base_link is the DH base frame turned by pi about z.
  base_link_from_dh_base: {xyz: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 3.141592653589793]}
  # tool0 -> camera body frame: camera +x along the tool's +z approach axis.
  tool0_to_camera: {xyz: [0.0, 0.0, 0.035], rpy: [0.0, -1.5707963, 0.0]}
  joint_limits:     # rad, shoulder_pan .. wrist_3
    - [-6.283185307179586, 6.283185307179586]
    - [-6.283185307179586, 6.283185307179586]
    - [-3.141592653589793, 3.141592653589793]
    - [-6.283185307179586, 6.283185307179586]
    - [-6.283185307179586, 6.283185307179586]
    - [-6.283185307179586, 6.283185307179586]
  min_camera_height: 0.25

# Inspection postures, joint order (shoulder_pan, shoulder_lift, elbow, wrist_1,
# wrist_2, wrist_3). The list order is the route's viewpoint order.
postures:
  - {name: forward,     q: [0.0, -0.6, 0.9, -0.3, 0.0, 0.0]}
  - {name: raised,      q: [0.0, -1.1, 0.7, 0.4, 0.0, 0.0]}
  - {name: lowered,     q: [0.0, -0.2, 1.0, -0.8, 0.0, 0.0]}
  - {name: left_reach,  q: [1.2, -0.7, 0.9, -0.2, 0.0, 0.0]}
  - {name: right_reach, q: [-1.2, -0.7, 0.9, -0.2, 0.0, 0.0]}
