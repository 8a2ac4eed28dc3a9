# The Acrobot (Spong, "The swing up control problem for the Acrobot", IEEE Control
# Systems 1995): a planar double pendulum driven at the elbow only; the shoulder
# joint is passive. Slender uniform links, both angles counter-clockwise, 0 pointing
# down (gravity -y); theta2 is relative to link 1.
name: acrobot
title: Acrobot, passive shoulder, actuated elbow
gravity: [0, -g, 0]
parameters:
  m1: {value: 1.0, latex: 'm_1', doc: 'mass of link 1'}
  m2: {value: 1.0, latex: 'm_2', doc: 'mass of link 2'}
  l1: {value: 1.0, latex: 'l_1', doc: 'length of link 1'}
  l2: {value: 1.0, latex: 'l_2', doc: 'length of link 2'}
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: link1
    joint: {name: theta1, type: revolute, axis: [0, 0, 1], actuated: false}
    mass: m1
    com: [0, -l1/2, 0]
    inertia: {izz: m1*l1^2/12}
  - name: link2
    joint: {name: theta2, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [0, -l1, 0]}
    mass: m2
    com: [0, -l2/2, 0]
    inertia: {izz: m2*l2^2/12}
