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
  right:
    joints: [vx300s_right/waist, vx300s_right/shoulder, vx300s_right/elbow,
             vx300s_right/forearm_roll, vx300s_right/wrist_angle, vx300s_right/wrist_rotate]
    ee: {body: vx300s_right/gripper_link, pos: [0.13, 0.0, 0.0], quat: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
    gripper: {joints: [vx300s_right/left_finger, vx300s_right/right_finger], open: [0.057, -0.057], closed: [0.021, -0.021]}
    home: [0.0, -0.96, 1.16, 0.0, -0.3, 0.0]
