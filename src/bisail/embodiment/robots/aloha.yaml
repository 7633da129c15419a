# ALOHA-style pair of ViperX 300 6-DoF arms, read from the gym-aloha package's MJCF and meshes.
# gym-aloha places the arms at x = -/+0.469 m facing each other along x, with the table centred at
# y = 0.6 m; the transform turns that into bisail's frame: x forward, y left, z up, origin midway
# between the arm bases on the table top (a rotation of -90 degrees about z, then a shift).
name: aloha
model: pkg://gym_aloha/assets/bimanual_viperx_transfer_cube.xml
transform: {pos: [-0.5, 0.0, 0.0], quat: [0.7071067811865476, 0.0, 0.0, -0.7071067811865476]}
remove_bodies: [box, midair]
arms:
  left:
    joints: [vx300s_left/waist, vx300s_left/shoulder, vx300s_left/elbow,
             vx300s_left/forearm_roll, vx300s_left/wrist_angle, vx300s_left/wrist_rotate]
    # Between the finger pads, 13 cm along gripper_link's x (its approach axis); rotated +90 degrees
    # about y so that the tool z is the approach direction and y the finger opening.
    ee: {body: vx300s_left/gripper_link, pos: [0.13, 0.0, 0.0], quat: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    gripper: {joints: [vx300s_left/left_finger, vx300s_left/right_finger], open: [0.057, -0.057], closed: [0.021, -0.021]}
    home: [0.0, -0.96, 1.16, 0.0, -0.3, 0.0]
    # Joint rate limits of the safety gate, from the manufacturer: Trossen Robotics' (Interbotix) MoveIt
    # joint limits for the vx300s (interbotix_xsarm_moveit/config/joint_limits/vx300s_joint_limits.yaml:
    # 3.14 rad/s and 5.0 rad/s^2 on every arm joint). 3.14 rad/s is also the no-load speed of the
    # DYNAMIXEL XM540-W270 (30 rev/min at 12 V, ROBOTIS e-Manual) that drives the first five joints; the
    # wrist rotate's XM430-W350 is faster (46 rev/min), its limit the same 3.14.
    max_velocity: [3.14, 3.14, 3.14, 3.14, 3.14, 3.14]
    max_acceleration: [5.0, 5.0, 5.0, 5.0, 5.0, 5.0]
    # Trossen's default (firmware) joint limits of the ViperX-300 6DOF, in degrees waist +-180, shoulder
    # +-101, elbow -101..92, forearm roll +-180, wrist angle -107..130, wrist rotate +-180 (Interbotix
    # X-Series arm docs, vx300s specifications); the gate takes the tighter of these and the model's.
    min_position: [-3.1416, -1.7628, -1.7628, -3.1416, -1.8675, -3.1416]
    max_position: [3.1416, 1.7628, 1.6057, 3.1416, 2.2689, 3.1416]
  right:
    joints: [vx300s_right/waist, vx300s_right/shoulder, vx300s_right/elbow,
             vx300s_right/forearm_roll, vx300s_right/wrist_angle, vx300s_right/wrist_rotate]
    ee: {body: vx300s_right/gripper_link, pos: [0.13, 0.0, 0.0], quat: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    gripper: {joints: [vx300s_right/left_finger, vx300s_right/right_finger], open: [0.057, -0.057], closed: [0.021, -0.021]}
    home: [0.0, -0.96, 1.16, 0.0, -0.3, 0.0]
    max_velocity: [3.14, 3.14, 3.14, 3.14, 3.14, 3.14]  # as the left arm's (sources there)
    max_acceleration: [5.0, 5.0, 5.0, 5.0, 5.0, 5.0]
    min_position: [-3.1416, -1.7628, -1.7628, -3.1416, -1.8675, -3.1416]
    max_position: [3.1416, 1.7628, 1.6057, 3.1416, 2.2689, 3.1416]
# The safety gate's workspace box for the end effectors: the gym-aloha table's footprint, from its top
# (z = 0) to 0.6 m above it.
workspace: {min: [-0.28, -0.6, 0.0], max: [0.48, 0.6, 0.6]}
