# The Stanford-type spherical RRP arm: a base turning about the vertical, a
# shoulder about a horizontal axis and a prismatic boom, its mass m3 at the end.
name: stanford_rrp
title: Stanford-type RRP arm (point mass on the prismatic link)
gravity: [0, 0, -g]
parameters: {I1: 0.2, I2: 0.1, m3: 2, g: 9.81}
links:
  - name: base_turn
    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}
    inertia: {izz: I1}
  - name: shoulder
    joint: {name: theta2, type: revolute, axis: [0, 1, 0]}
    inertia: {ixx: I2, iyy: I2, izz: I2}
  - name: boom
    joint: {name: d3, type: prismatic, axis: [0, 0, 1]}
    mass: m3
