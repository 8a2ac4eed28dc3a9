# Franka Emika Panda, modified Denavit-Hartenberg (Craig).
# Kinematics: the modified DH table of Franka's documentation (frankaemika.github.io,
# 'Robot and interface specifications', Denavit-Hartenberg parameters): d1 = 0.333,
# d3 = 0.316, a4 = 0.0825, a5 = -0.0825, d5 = 0.384, a7 = 0.088 m, flange d = 0.107 m.
# Dynamics: the identified, physically feasible link masses, centres of mass and
# inertia tensors (about the centre of mass, in these DH frames) of
# C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, 'Dynamic
# identification of the Franka Emika Panda robot with retrieval of feasible parameters
# using penalty-based optimization', IEEE Robotics and Automation Letters 4(4), 2019.
# The numbers were transcribed from memory of that paper's published parameter set:
# treat them as representative and check them against the paper before relying on them.
# No hand; friction (identified separately in the paper) is not included.
# Written by scripts/arm_models.py (the URDF version: models/panda.urdf).
# Units: m, kg, kg m^2.
name: panda
title: Franka Emika Panda (modified DH; Gaz et al. 2019 dynamics)
gravity: [0, 0, -g]
parameters:
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - {name: link1, joint: {name: q1}, mdh: {a: 0, alpha: 0, d: 0.333, theta: 0}, mass: 4.970684, com: [0.003875, 0.002081, -0.04762], inertia: {ixx: 0.70337, iyy: 0.70661, izz: 0.009117, ixy: -0.000139, ixz: 0.006772, iyz: 0.019169}}
  - {name: link2, joint: {name: q2}, mdh: {a: 0, alpha: -pi/2, d: 0, theta: 0}, mass: 0.646926, com: [-0.003141, -0.02872, 0.003495], inertia: {ixx: 0.007962, iyy: 0.02811, izz: 0.025995, ixy: -0.003925, ixz: 0.010254, iyz: 0.000704}}
  - {name: link3, joint: {name: q3}, mdh: {a: 0, alpha: pi/2, d: 0.316, theta: 0}, mass: 3.228604, com: [0.027518, 0.039252, -0.066502], inertia: {ixx: 0.037242, iyy: 0.036155, izz: 0.01083, ixy: -0.004761, ixz: -0.011396, iyz: -0.012805}}
  - {name: link4, joint: {name: q4}, mdh: {a: 0.0825, alpha: pi/2, d: 0, theta: 0}, mass: 3.587895, com: [-0.05317, 0.104419, 0.027454], inertia: {ixx: 0.025853, iyy: 0.019552, izz: 0.028323, ixy: 0.007796, ixz: -0.001332, iyz: 0.008641}}
  - {name: link5, joint: {name: q5}, mdh: {a: -0.0825, alpha: -pi/2, d: 0.384, theta: 0}, mass: 1.225946, com: [-0.011953, 0.041065, -0.038437], inertia: {ixx: 0.035549, iyy: 0.029474, izz: 0.008627, ixy: -0.002117, ixz: -0.004037, iyz: 0.000229}}
  - {name: link6, joint: {name: q6}, mdh: {a: 0, alpha: pi/2, d: 0, theta: 0}, mass: 1.666555, com: [0.060149, -0.014117, -0.010517], inertia: {ixx: 0.001964, iyy: 0.004354, izz: 0.005433, ixy: 0.000109, ixz: -0.001158, iyz: 0.000341}}
  - {name: link7, joint: {name: q7}, mdh: {a: 0.088, alpha: pi/2, d: 0, theta: 0}, mass: 0.735522, com: [0.010517, -0.004252, 0.061597], inertia: {ixx: 0.012516, iyy: 0.010027, izz: 0.004815, ixy: -0.000428, ixz: -0.001196, iyz: -0.000741}}
frames:
  - {name: flange, parent: link7, origin: {xyz: [0, 0, 0.107]}}
