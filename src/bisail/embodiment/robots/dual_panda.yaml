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
  right:
    model: pkg://pybullet_data/franka_panda/panda.urdf
    base: {pos: [0.0, -0.4, 0.0]}
    joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    ee: {body: panda_grasptarget}
    gripper: {joints: [panda_finger_joint1, panda_finger_joint2], open: [0.04, 0.04], closed: [0.0, 0.0]}
    home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
table: {center: [0.45, 0.0], size: [1.3, 1.8], thickness: 0.04}
