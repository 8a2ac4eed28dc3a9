# Universal Robots UR5, standard Denavit-Hartenberg.
# Kinematics: the DH table Universal Robots publishes for the UR5 (support article
# 'DH parameters for calculations of kinematics and dynamics', universal-robots.com):
# d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m,
# alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
# Masses and centres of mass (in these DH frames): the values of the same UR article,
# transcribed from memory: representative, check them against that article.
# Inertia tensors: UR publishes none. These are representative values: the diagonal
# cylinder approximations of the ur_description ROS package (ur5.urdf.xacro,
# github.com/ros-industrial/universal_robot), assigned to the DH frames by each link's
# long axis. Not an identified model of a real UR5.
# Written by scripts/arm_models.py (the URDF version: models/ur5.urdf).
# Units: m, kg, kg m^2.
name: ur5
title: Universal Robots UR5 (standard DH)
gravity: [0, 0, -g]
parameters:
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - {name: link1, joint: {name: q1}, dh: {a: 0, alpha: pi/2, d: 0.089159, theta: 0}, mass: 3.7, com: [0, -0.02561, 0.00193], inertia: {ixx: 0.010267495893, iyy: 0.00666, izz: 0.010267495893}}
  - {name: link2, joint: {name: q2}, dh: {a: -0.425, alpha: 0, d: 0, theta: 0}, mass: 8.393, com: [0.2125, 0, 0.11336], inertia: {ixx: 0.0151074, iyy: 0.22689067591, izz: 0.22689067591}}
  - {name: link3, joint: {name: q3}, dh: {a: -0.39225, alpha: 0, d: 0, theta: 0}, mass: 2.33, com: [0.15, 0, 0.0265], inertia: {ixx: 0.004095, iyy: 0.049443313556, izz: 0.049443313556}}
  - {name: link4, joint: {name: q4}, dh: {a: 0, alpha: pi/2, d: 0.10915, theta: 0}, mass: 1.219, com: [0, -0.0018, 0.01634], inertia: {ixx: 0.111172755531, iyy: 0.111172755531, izz: 0.21942}}
  - {name: link5, joint: {name: q5}, dh: {a: 0, alpha: -pi/2, d: 0.09465, theta: 0}, mass: 1.219, com: [0, 0.0018, 0.01634], inertia: {ixx: 0.111172755531, iyy: 0.111172755531, izz: 0.21942}}
  - {name: link6, joint: {name: q6}, dh: {a: 0, alpha: 0, d: 0.0823, theta: 0}, mass: 0.1879, com: [0, 0, -0.001159], inertia: {ixx: 0.0171364731454, iyy: 0.0171364731454, izz: 0.033822}}
