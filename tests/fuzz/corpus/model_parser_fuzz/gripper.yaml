# A kinematic tree: a wrist turning a palm about z, with two parallel fingers sliding
# along +y and -y (prismatic joints, both children of the palm). The fingers are
# branches of the tree, so M(finger_left, finger_right) = 0 exactly. The wrist is
# driven through a gear (rotor: reflected inertia r^2 J_m added to M), the fingers
# have viscous and Coulomb friction (smooth model, D = b qdot + f_c tanh(qdot/eps)).
# Representative values, m, kg, kg m^2, N s/m, N.
name: gripper
title: Parallel gripper on a geared wrist (a kinematic tree with friction)
gravity: [0, 0, -g]
parameters:
  g: {value: 9.81, doc: 'acceleration of gravity'}
  Jm: {value: 1.2e-5, doc: 'wrist motor rotor inertia'}
  r: {value: 50, doc: 'wrist gear ratio'}
  bf: {value: 2, doc: 'finger viscous friction'}
  fc: {value: 0.5, doc: 'finger Coulomb friction'}
links:
  - name: palm
    joint: {name: wrist, axis: [0, 0, 1], rotor: {inertia: Jm, gear_ratio: r}, friction: {viscous: 0.01}}
    mass: 0.6
    com: [0, 0, 0.03]
    inertia: {ixx: 0.0008, iyy: 0.0006, izz: 0.0009}
  - name: finger_left
    parent: palm
    joint: {name: left, type: prismatic, axis: [0, 1, 0], friction: {viscous: bf, coulomb: fc, model: smooth, smoothing: 0.01}}
    origin: {xyz: [0, 0.01, 0.06]}
    mass: 0.08
    com: [0, 0.005, 0.02]
    inertia: {ixx: 1.5e-5, iyy: 1.2e-5, izz: 0.6e-5}
  - name: finger_right
    parent: palm
    joint: {name: right, type: prismatic, axis: [0, -1, 0], friction: {viscous: bf, coulomb: fc, model: sign}}
    origin: {xyz: [0, -0.01, 0.06]}
    mass: 0.08
    com: [0, -0.005, 0.02]
    inertia: {ixx: 1.5e-5, iyy: 1.2e-5, izz: 0.6e-5}
