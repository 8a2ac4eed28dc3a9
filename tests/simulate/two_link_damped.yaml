# The two-link arm of lecture 2 (models/two_link_general.yaml) with viscous damping
# in both joints, for the simulator's test that the energy of the free, damped
# motion decreases monotonically (tests/simulate_test.cpp).
name: two_link_damped
title: Planar 2R arm with viscous joint damping
gravity: [0, -g, 0]
parameters:
  m1: 1.0
  m2: 1.0
  l1: 1.0
  lc1: 0.5
  lc2: 0.5
  I1: 1/12
  I2: 1/12
  b1: {value: 0.2, doc: 'viscous damping of joint 1, N m s/rad'}
  b2: {value: 0.1, doc: 'viscous damping of joint 2, N m s/rad'}
  g: 9.81
links:
  - name: link1
    joint: {name: theta1, type: revolute, axis: [0, 0, 1], damping: b1}
    mass: m1
    com: [lc1, 0, 0]
    inertia: {ixx: 0, iyy: I1, izz: I1}
  - name: link2
    joint: {name: theta2, type: revolute, axis: [0, 0, 1], damping: b2}
    origin: {xyz: [l1, 0, 0]}
    mass: m2
    com: [lc2, 0, 0]
    inertia: {ixx: 0, iyy: I2, izz: I2}
