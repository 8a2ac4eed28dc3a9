# Lecture 2: planar 2R arm with general links (NPTEL, Collaborative Robots (Cobots),
# week 6, lecture 27: Newton-Euler formulation of the two-link planar arm).
# Link i has mass m_i, length l_i, its centre of mass at distance lc_i from joint i
# along the link, and moment of inertia I_i about its centre of mass (about z).
# Angles from the x-axis (theta2 relative to link 1), gravity along -y. The length
# l2 of the last link does not enter the dynamics (only lc2 does): no parameter.
# The motion is planar about z, so only izz enters the dynamics; ixx = 0, iyy = I_i
# make the tensor physically valid (a slender link along x).
# With the defaults (m = 1, l = 1, lc = l/2, I = m l^2/12) it is the same arm as
# two_link_planar.yaml (lecture 1), which makes the two a cross-check of each other.
name: two_link_general
title: Planar 2R arm, general links (mass, centre of mass, moment of inertia)
gravity: [0, -g, 0]
parameters:
  m1: {value: 1.0, latex: 'm_1', doc: 'mass of link 1'}
  m2: {value: 1.0, latex: 'm_2', doc: 'mass of link 2'}
  l1: {value: 1.0, latex: 'l_1', doc: 'length of link 1'}
  lc1: {value: 0.5, latex: 'l_{c1}', doc: 'distance from joint 1 to the centre of mass of link 1'}
  lc2: {value: 0.5, latex: 'l_{c2}', doc: 'distance from joint 2 to the centre of mass of link 2'}
  I1: {value: 1/12, latex: 'I_1', doc: 'moment of inertia of link 1 about its centre of mass (z)'}
  I2: {value: 1/12, latex: 'I_2', doc: 'moment of inertia of link 2 about its centre of mass (z)'}
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: link1
    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [0, 0, 0]}
    mass: m1
    com: [lc1, 0, 0]
    inertia: {ixx: 0, iyy: I1, izz: I1}
  - name: link2
    joint: {name: theta2, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [l1, 0, 0]}
    mass: m2
    com: [lc2, 0, 0]
    inertia: {ixx: 0, iyy: I2, izz: I2}
