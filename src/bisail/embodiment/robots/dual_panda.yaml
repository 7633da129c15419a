# Two Franka Panda arms from pybullet_data's franka_panda/panda.urdf (Apache-2.0; in the pybullet
# wheel, extra bisail[franka]), side by side 0.8 m apart, both facing +x over a shared table.
name: dual_panda
arms:
  left:
    model: pkg://pybullet_data/franka_panda/panda.urdf
    base: {pos: [0.0, 0.4, 0.0]}
    joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    # panda_grasptarget is 10.5 cm beyond the hand flange: between the fingertips, z = approach.
    ee: {body: panda_grasptarget}
    gripper: {joints: [panda_finger_joint1, panda_finger_joint2], open: [0.04, 0.04], closed: [0.0, 0.0]}
    home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    # Joint rate limits of the safety gate: Franka's published limits for the Panda (FCI documentation,
    # "Robot and interface specifications"; libfranka's kMaxJointVelocity / kMaxJointAcceleration).
    max_velocity: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
    max_acceleration: [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
    # Franka's published joint position limits (same source), tighter than pybullet_data's URDF.
    min_position: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
    max_position: [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
  right:
    model: pkg://pybullet_data/franka_panda/panda.urdf
    base: {pos: [0.0, -0.4, 0.0]}
    joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    ee: {body: panda_grasptarget}
    gripper: {joints: [panda_finger_joint1, panda_finger_joint2], open: [0.04, 0.04], closed: [0.0, 0.0]}
    home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    max_velocity: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]  # as the left arm's (source there)
    max_acceleration: [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0]
    min_position: [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
    max_position: [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
table: {center: [0.45, 0.0], size: [1.3, 1.8], thickness: 0.04}
# The safety gate's workspace box for the end effectors: the table's footprint, from its top to 1 m above.
workspace: {min: [-0.2, -0.9, 0.0], max: [1.1, 0.9, 1.0]}
