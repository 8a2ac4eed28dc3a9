# Lecture 1 (ME G511, Lecture 24): planar 2R arm with slender uniform links.
name: two_link_planar
title: Planar 2R arm, slender uniform links
gravity: [0, -g, 0]
parameters:
  m1: {value: 1.0, latex: 'm_1', doc: 'mass of link 1'}
  m2: {value: 1.0, latex: 'm_2', doc: 'mass of link 2'}
  L1: {value: 1.0, latex: 'L_1', doc: 'length of link 1'}
  L2: {value: 1.0, latex: 'L_2', doc: 'length of link 2'}
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: link1
    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [0, 0, 0]}
    mass: m1
    com: [L1/2, 0, 0]
    inertia: {ixx: 0, iyy: m1*L1^2/12, izz: m1*L1^2/12}
  - name: link2
    joint: {name: theta2, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [L1, 0, 0]}
    mass: m2
    com: [L2/2, 0, 0]
    inertia: {ixx: 0, iyy: m2*L2^2/12, izz: m2*L2^2/12}
