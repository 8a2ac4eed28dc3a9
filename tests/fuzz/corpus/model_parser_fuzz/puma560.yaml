# PUMA 560, standard Denavit-Hartenberg, with the kinematic and inertial parameters
# of Peter Corke's Robotics Toolbox model mdl_puma560 (P. Corke, Robotics, Vision and
# Control, Springer; Robotics Toolbox for MATLAB, mdl_puma560.m). Those come from
# B. Armstrong, O. Khatib, J. Burdick, "The explicit dynamic model and inertial
# parameters of the PUMA 560 arm", IEEE ICRA 1986, pp. 510-518, as compiled in
# P. Corke, B. Armstrong-Helouvry, "A search for consensus among model parameters
# reported for the PUMA 560 robot", IEEE ICRA 1994.
# Units: m, kg, kg m^2. Centres of mass r_i and inertias (about the centre of mass,
# link-frame axes, products of inertia 0) are in DH link frame i.
# Every length and inertial value is a parameter (the published value is its
# default), so that the equations stay symbolic; the twists alpha_i are numbers.
# The inertias are kept exactly as published, although two of them are not
# physically consistent: they break the triangle inequality (each principal moment
# of a rigid body is at most the sum of the other two):
#  - link 1: (Ixx, Iyy, Izz) = (0, 0.35, 0), and 0 + 0 < 0.35. Link 1 only rotates
#    about its own y axis (joint 1's axis z0 is y1, since alpha1 = pi/2), so only
#    Iyy1 enters the dynamics; Ixx1 and Izz1 change no result.
#  - link 3: (0.066, 0.086, 0.0125), and 0.066 + 0.0125 < 0.086. Ixx3 enters through
#    joint 1's motion.
# eomgen rejects such tensors unless told otherwise: `allow_inconsistent_inertia:
# true` below makes them warnings (FILE:LINE:COL: warning: ..., one per link), so
# that the results are those of the published model (and of the Toolbox).
# Link 1's mass is 0 in the published model; with its centre of mass at the frame 1
# origin (on joint 1's axis, fixed in the base) it would not enter anyway.
name: puma560
title: PUMA 560 (standard DH, Corke / Armstrong et al. parameters)
allow_inconsistent_inertia: true   # the published inertias of links 1 and 3 (see above)
gravity: [0, 0, -g]
parameters:
  a2: {value: 0.4318, latex: 'a_2', doc: 'DH a of link 2 (upper arm length)'}
  a3: {value: 0.0203, latex: 'a_3', doc: 'DH a of link 3 (elbow offset)'}
  d3: {value: 0.15005, latex: 'd_3', doc: 'DH d of link 3 (shoulder offset)'}
  d4: {value: 0.4318, latex: 'd_4', doc: 'DH d of link 4 (forearm length)'}
  m1: {value: 0, latex: 'm_1', doc: 'mass of link 1'}
  rx1: {value: 0, latex: 'r_{x1}', doc: 'centre of mass of link 1, x'}
  ry1: {value: 0, latex: 'r_{y1}', doc: 'centre of mass of link 1, y'}
  rz1: {value: 0, latex: 'r_{z1}', doc: 'centre of mass of link 1, z'}
  Ixx1: {value: 0, latex: 'I_{xx1}', doc: 'inertia of link 1 about its centre of mass, xx'}
  Iyy1: {value: 0.35, latex: 'I_{yy1}', doc: 'inertia of link 1 about its centre of mass, yy'}
  Izz1: {value: 0, latex: 'I_{zz1}', doc: 'inertia of link 1 about its centre of mass, zz'}
  m2: {value: 17.4, latex: 'm_2', doc: 'mass of link 2'}
  rx2: {value: -0.3638, latex: 'r_{x2}', doc: 'centre of mass of link 2, x'}
  ry2: {value: 0.006, latex: 'r_{y2}', doc: 'centre of mass of link 2, y'}
  rz2: {value: 0.2275, latex: 'r_{z2}', doc: 'centre of mass of link 2, z'}
  Ixx2: {value: 0.13, latex: 'I_{xx2}', doc: 'inertia of link 2 about its centre of mass, xx'}
  Iyy2: {value: 0.524, latex: 'I_{yy2}', doc: 'inertia of link 2 about its centre of mass, yy'}
  Izz2: {value: 0.539, latex: 'I_{zz2}', doc: 'inertia of link 2 about its centre of mass, zz'}
  m3: {value: 4.8, latex: 'm_3', doc: 'mass of link 3'}
  rx3: {value: -0.0203, latex: 'r_{x3}', doc: 'centre of mass of link 3, x'}
  ry3: {value: -0.0141, latex: 'r_{y3}', doc: 'centre of mass of link 3, y'}
  rz3: {value: 0.070, latex: 'r_{z3}', doc: 'centre of mass of link 3, z'}
  Ixx3: {value: 0.066, latex: 'I_{xx3}', doc: 'inertia of link 3 about its centre of mass, xx'}
  Iyy3: {value: 0.086, latex: 'I_{yy3}', doc: 'inertia of link 3 about its centre of mass, yy'}
  Izz3: {value: 0.0125, latex: 'I_{zz3}', doc: 'inertia of link 3 about its centre of mass, zz'}
  m4: {value: 0.82, latex: 'm_4', doc: 'mass of link 4'}
  rx4: {value: 0, latex: 'r_{x4}', doc: 'centre of mass of link 4, x'}
  ry4: {value: 0.019, latex: 'r_{y4}', doc: 'centre of mass of link 4, y'}
  rz4: {value: 0, latex: 'r_{z4}', doc: 'centre of mass of link 4, z'}
  Ixx4: {value: 1.8e-3, latex: 'I_{xx4}', doc: 'inertia of link 4 about its centre of mass, xx'}
  Iyy4: {value: 1.3e-3, latex: 'I_{yy4}', doc: 'inertia of link 4 about its centre of mass, yy'}
  Izz4: {value: 1.8e-3, latex: 'I_{zz4}', doc: 'inertia of link 4 about its centre of mass, zz'}
  m5: {value: 0.34, latex: 'm_5', doc: 'mass of link 5'}
  rx5: {value: 0, latex: 'r_{x5}', doc: 'centre of mass of link 5, x'}
  ry5: {value: 0, latex: 'r_{y5}', doc: 'centre of mass of link 5, y'}
  rz5: {value: 0, latex: 'r_{z5}', doc: 'centre of mass of link 5, z'}
  Ixx5: {value: 0.3e-3, latex: 'I_{xx5}', doc: 'inertia of link 5 about its centre of mass, xx'}
  Iyy5: {value: 0.4e-3, latex: 'I_{yy5}', doc: 'inertia of link 5 about its centre of mass, yy'}
  Izz5: {value: 0.3e-3, latex: 'I_{zz5}', doc: 'inertia of link 5 about its centre of mass, zz'}
  m6: {value: 0.09, latex: 'm_6', doc: 'mass of link 6'}
  rx6: {value: 0, latex: 'r_{x6}', doc: 'centre of mass of link 6, x'}
  ry6: {value: 0, latex: 'r_{y6}', doc: 'centre of mass of link 6, y'}
  rz6: {value: 0.032, latex: 'r_{z6}', doc: 'centre of mass of link 6, z'}
  Ixx6: {value: 0.15e-3, latex: 'I_{xx6}', doc: 'inertia of link 6 about its centre of mass, xx'}
  Iyy6: {value: 0.15e-3, latex: 'I_{yy6}', doc: 'inertia of link 6 about its centre of mass, yy'}
  Izz6: {value: 0.04e-3, latex: 'I_{zz6}', doc: 'inertia of link 6 about its centre of mass, zz'}
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: link1
    joint: {name: q1, type: revolute}
    dh: {a: 0, alpha: pi/2, d: 0, theta: 0}
    mass: m1
    com: [rx1, ry1, rz1]
    inertia: {ixx: Ixx1, iyy: Iyy1, izz: Izz1}
  - name: link2
    joint: {name: q2, type: revolute}
    dh: {a: a2, alpha: 0, d: 0, theta: 0}
    mass: m2
    com: [rx2, ry2, rz2]
    inertia: {ixx: Ixx2, iyy: Iyy2, izz: Izz2}
  - name: link3
    joint: {name: q3, type: revolute}
    dh: {a: a3, alpha: -pi/2, d: d3, theta: 0}
    mass: m3
    com: [rx3, ry3, rz3]
    inertia: {ixx: Ixx3, iyy: Iyy3, izz: Izz3}
  - name: link4
    joint: {name: q4, type: revolute}
    dh: {a: 0, alpha: pi/2, d: d4, theta: 0}
    mass: m4
    com: [rx4, ry4, rz4]
    inertia: {ixx: Ixx4, iyy: Iyy4, izz: Izz4}
  - name: link5
    joint: {name: q5, type: revolute}
    dh: {a: 0, alpha: -pi/2, d: 0, theta: 0}
    mass: m5
    com: [rx5, ry5, rz5]
    inertia: {ixx: Ixx5, iyy: Iyy5, izz: Izz5}
  - name: link6
    joint: {name: q6, type: revolute}
    dh: {a: 0, alpha: 0, d: 0, theta: 0}
    mass: m6
    com: [rx6, ry6, rz6]
    inertia: {ixx: Ixx6, iyy: Iyy6, izz: Izz6}
