# The Furuta (rotary) pendulum: a horizontal arm turned by theta1 about the
# vertical, and at its end a uniform rod of length L2 turning by theta2 about the
# arm's own axis, theta2 = 0 upright (e.g. Cazzolato and Prime, "On the dynamics of
# the Furuta pendulum", J. Control Sci. Eng. 2011, with the rod as a slender bar).
name: furuta_pendulum
title: Furuta pendulum
gravity: [0, 0, -g]
parameters: {m1: 0.3, m2: 0.1, L1: 0.2, L2: 0.3, J1: 0.002, g: 9.81}
links:
  - name: arm
    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}
    mass: m1
    com: [L1/2, 0, 0]
    inertia: {izz: J1}
  - name: rod
    joint: {name: theta2, type: revolute, axis: [1, 0, 0]}
    origin: {xyz: [L1, 0, 0]}
    mass: m2
    com: [0, 0, L2/2]
    inertia: {ixx: m2*L2^2/12, iyy: m2*L2^2/12}
