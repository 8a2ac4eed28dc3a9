# SCARA arm (RRPR): shoulder and elbow revolute about the vertical z, a vertical
# prismatic quill, and a wrist roll about z. The classic arrangement of
# M. W. Spong, S. Hutchinson, M. Vidyasagar, Robot Modeling and Control (Wiley, 2006),
# ch. 3 (the SCARA manipulator example); frames here are placed URDF-style with `origin`.
# Default values are representative of a table-top SCARA of about 600 mm reach
# (link lengths 325 + 275 mm, 200 mm stroke; similar in size to the Adept Cobra s600
# or the Epson LS6); they are illustrative, not taken from a datasheet.
# Inertias are about each link's centre of mass, link-frame axes: links 1 and 2 as
# boxes along x, the quill as a rod along z, the wrist/tool flange as a short cylinder.
# The quill axis points down: d3 > 0 lowers the quill. Gravity along -z.
name: scara
title: SCARA arm (RRPR)
gravity: [0, 0, -g]
parameters:
  h1: {value: 0.4, latex: 'h_1', doc: 'height of the shoulder joint above the base'}
  a1: {value: 0.325, latex: 'a_1', doc: 'length of link 1 (shoulder to elbow)'}
  a2: {value: 0.275, latex: 'a_2', doc: 'length of link 2 (elbow to quill axis)'}
  L3: {value: 0.2, latex: 'L_3', doc: 'length of the quill (joint 3 frame to wrist)'}
  m1: {value: 6.0, latex: 'm_1', doc: 'mass of link 1'}
  m2: {value: 4.0, latex: 'm_2', doc: 'mass of link 2'}
  m3: {value: 1.0, latex: 'm_3', doc: 'mass of the quill'}
  m4: {value: 0.5, latex: 'm_4', doc: 'mass of the wrist and tool flange'}
  lc1: {value: 0.16, latex: 'l_{c1}', doc: 'centre of mass of link 1 along x1'}
  lc2: {value: 0.13, latex: 'l_{c2}', doc: 'centre of mass of link 2 along x2'}
  lc4: {value: 0.025, latex: 'l_{c4}', doc: 'centre of mass of the wrist below its joint'}
  Ixx1: {value: 0.01, latex: 'I_{xx1}', doc: 'inertia of link 1 about its centre, x'}
  Iyy1: {value: 0.058, latex: 'I_{yy1}', doc: 'inertia of link 1 about its centre, y'}
  Izz1: {value: 0.058, latex: 'I_{zz1}', doc: 'inertia of link 1 about its centre, z'}
  Ixx2: {value: 0.0043, latex: 'I_{xx2}', doc: 'inertia of link 2 about its centre, x'}
  Iyy2: {value: 0.027, latex: 'I_{yy2}', doc: 'inertia of link 2 about its centre, y'}
  Izz2: {value: 0.027, latex: 'I_{zz2}', doc: 'inertia of link 2 about its centre, z'}
  Ixx3: {value: 0.0034, latex: 'I_{xx3}', doc: 'inertia of the quill about its centre, x'}
  Iyy3: {value: 0.0034, latex: 'I_{yy3}', doc: 'inertia of the quill about its centre, y'}
  Izz3: {value: 0.00005, latex: 'I_{zz3}', doc: 'inertia of the quill about its centre, z'}
  Ixx4: {value: 2.2e-4, latex: 'I_{xx4}', doc: 'inertia of the wrist about its centre, x'}
  Iyy4: {value: 2.2e-4, latex: 'I_{yy4}', doc: 'inertia of the wrist about its centre, y'}
  Izz4: {value: 2.3e-4, latex: 'I_{zz4}', doc: 'inertia of the wrist about its centre, z'}
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: link1
    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [0, 0, h1]}
    mass: m1
    com: [lc1, 0, 0]
    inertia: {ixx: Ixx1, iyy: Iyy1, izz: Izz1, ixy: 0, ixz: 0, iyz: 0}
  - name: link2
    joint: {name: theta2, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [a1, 0, 0]}
    mass: m2
    com: [lc2, 0, 0]
    inertia: {ixx: Ixx2, iyy: Iyy2, izz: Izz2, ixy: 0, ixz: 0, iyz: 0}
  - name: quill
    joint: {name: d3, type: prismatic, axis: [0, 0, -1]}
    origin: {xyz: [a2, 0, 0]}
    mass: m3
    com: [0, 0, -L3/2]
    inertia: {ixx: Ixx3, iyy: Iyy3, izz: Izz3, ixy: 0, ixz: 0, iyz: 0}
  - name: wrist
    joint: {name: theta4, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [0, 0, -L3]}
    mass: m4
    com: [0, 0, -lc4]
    inertia: {ixx: Ixx4, iyy: Iyy4, izz: Izz4, ixy: 0, ixz: 0, iyz: 0}
