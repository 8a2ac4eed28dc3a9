# Planar 3R arm with slender uniform links: lecture 1's two-link arm (ME G511,
# Lecture 24; see two_link_planar.yaml) with a third link added.
# Link i: mass m_i, length L_i, centre at L_i/2, moment of inertia m_i L_i^2/12 about
# its centre; angles from the x-axis, each relative to the previous link; gravity -y.
name: three_link_planar
title: Planar 3R arm, slender uniform links
gravity: [0, -g, 0]
parameters:
  m1: {value: 1.0, latex: 'm_1', doc: 'mass of link 1'}
  m2: {value: 1.0, latex: 'm_2', doc: 'mass of link 2'}
  m3: {value: 1.0, latex: 'm_3', doc: 'mass of link 3'}
  L1: {value: 1.0, latex: 'L_1', doc: 'length of link 1'}
  L2: {value: 1.0, latex: 'L_2', doc: 'length of link 2'}
  L3: {value: 1.0, latex: 'L_3', doc: 'length of link 3'}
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
  - name: link3
    joint: {name: theta3, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [L2, 0, 0]}
    mass: m3
    com: [L3/2, 0, 0]
    inertia: {ixx: 0, iyy: m3*L3^2/12, izz: m3*L3^2/12}
frames:
  - {name: tip, parent: link3, origin: {xyz: [L3, 0, 0]}}  # the end of link 3
