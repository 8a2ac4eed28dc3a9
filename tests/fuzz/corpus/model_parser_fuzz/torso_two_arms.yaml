# A kinematic tree: a torso turning about the vertical, carrying a fixed head and two
# planar 2R arms (shoulder and elbow pitch about y), one on each side. The arms are
# branches of the tree (parent: torso), so the mass matrix is sparse by structure:
# M_ij = 0 exactly for a joint of the left arm and one of the right arm.
# Representative values (uniform slender links), m, kg, kg m^2.
name: torso_two_arms
title: Torso with two 2R arms (a kinematic tree)
gravity: [0, 0, -g]
parameters:
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: torso
    joint: {name: yaw, axis: [0, 0, 1]}
    origin: {xyz: [0, 0, 0.8]}
    mass: 12
    com: [0, 0, 0.25]
    inertia: {ixx: 0.35, iyy: 0.3, izz: 0.12}
  - name: head
    parent: torso
    joint: {type: fixed}
    origin: {xyz: [0, 0, 0.6]}
    mass: 3
    com: [0.02, 0, 0.1]
    inertia: {ixx: 0.012, iyy: 0.012, izz: 0.01}
  - name: left_upper
    parent: torso
    joint: {name: left_shoulder, axis: [0, 1, 0]}
    origin: {xyz: [0, 0.22, 0.5], rpy: [0, 0, 0]}
    mass: 2
    com: [0.15, 0, 0]
    inertia: {ixx: 0.002, iyy: 0.015, izz: 0.015}
  - name: left_lower
    joint: {name: left_elbow, axis: [0, 1, 0]}
    origin: {xyz: [0.3, 0, 0]}
    mass: 1.2
    com: [0.125, 0, 0]
    inertia: {ixx: 0.001, iyy: 0.0063, izz: 0.0063}
  - name: right_upper
    parent: torso
    joint: {name: right_shoulder, axis: [0, 1, 0]}
    origin: {xyz: [0, -0.22, 0.5], rpy: [0, 0, 0]}
    mass: 2
    com: [0.15, 0, 0]
    inertia: {ixx: 0.002, iyy: 0.015, izz: 0.015}
  - name: right_lower
    joint: {name: right_elbow, axis: [0, 1, 0]}
    origin: {xyz: [0.3, 0, 0]}
    mass: 1.2
    com: [0.125, 0, 0]
    inertia: {ixx: 0.001, iyy: 0.0063, izz: 0.0063}
