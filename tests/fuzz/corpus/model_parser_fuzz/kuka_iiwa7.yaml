# KUKA LBR iiwa 7 R800, standard Denavit-Hartenberg.
# Geometry: the DH table of the KUKA LBR iiwa 7 R800 as commonly used in the literature
# (d1 = 0.340, d3 = 0.400, d5 = 0.400, d7 = 0.126 m, a_i = 0, alternating twists), e.g.
# Y. R. Sturz, L. M. Affolter, R. S. Smith, "Parameter identification of the KUKA LBR
# iiwa robot including constraints on physical feasibility", IFAC-PapersOnLine 50(1), 2017.
# Inertial values: masses, centres of mass and principal inertias of the links of the
# iiwa 7 description in the open-source iiwa_stack ROS package (S. Virga et al.,
# github.com/IFL-CAMP/iiwa_stack, iiwa7.xacro), which are CAD estimates. They are used
# here as given in the link frames of this DH model, so the model is a representative
# 7-dof arm for benchmarks and tests, not an identified model of the real robot.
# Units: m, kg, kg m^2.
name: kuka_iiwa7
title: KUKA LBR iiwa 7 R800 (standard DH; iiwa_stack inertial estimates)
gravity: [0, 0, -g]
parameters:
  d1: {value: 0.340, doc: 'DH d of link 1 (base to shoulder)'}
  d3: {value: 0.400, doc: 'DH d of link 3 (upper arm)'}
  d5: {value: 0.400, doc: 'DH d of link 5 (forearm)'}
  d7: {value: 0.126, doc: 'DH d of link 7 (flange)'}
  m1: 3.4525
  cx1: 0
  cy1: -0.03
  cz1: 0.12
  Ixx1: 0.02183
  Iyy1: 0.007703
  Izz1: 0.02083
  m2: 3.4821
  cx2: 0.0003
  cy2: 0.059
  cz2: 0.042
  Ixx2: 0.02076
  Iyy2: 0.02179
  Izz2: 0.00779
  m3: 4.05623
  cx3: 0
  cy3: 0.03
  cz3: 0.13
  Ixx3: 0.03204
  Iyy3: 0.00972
  Izz3: 0.03042
  m4: 3.4822
  cx4: 0
  cy4: 0.067
  cz4: 0.034
  Ixx4: 0.02178
  Iyy4: 0.02075
  Izz4: 0.007785
  m5: 2.1633
  cx5: 0.0001
  cy5: 0.021
  cz5: 0.076
  Ixx5: 0.01287
  Iyy5: 0.005708
  Izz5: 0.01112
  m6: 2.3466
  cx6: 0
  cy6: 0.0006
  cz6: 0.0004
  Ixx6: 0.006509
  Iyy6: 0.006259
  Izz6: 0.004527
  m7: 3.129
  cx7: 0
  cy7: 0
  cz7: 0.02
  Ixx7: 0.01464
  Iyy7: 0.01465
  Izz7: 0.002872
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - {name: link1, joint: {name: q1}, dh: {a: 0, alpha: -pi/2, d: d1, theta: 0}, mass: m1, com: [cx1, cy1, cz1], inertia: {ixx: Ixx1, iyy: Iyy1, izz: Izz1}}
  - {name: link2, joint: {name: q2}, dh: {a: 0, alpha: pi/2, d: 0, theta: 0}, mass: m2, com: [cx2, cy2, cz2], inertia: {ixx: Ixx2, iyy: Iyy2, izz: Izz2}}
  - {name: link3, joint: {name: q3}, dh: {a: 0, alpha: pi/2, d: d3, theta: 0}, mass: m3, com: [cx3, cy3, cz3], inertia: {ixx: Ixx3, iyy: Iyy3, izz: Izz3}}
  - {name: link4, joint: {name: q4}, dh: {a: 0, alpha: -pi/2, d: 0, theta: 0}, mass: m4, com: [cx4, cy4, cz4], inertia: {ixx: Ixx4, iyy: Iyy4, izz: Izz4}}
  - {name: link5, joint: {name: q5}, dh: {a: 0, alpha: -pi/2, d: d5, theta: 0}, mass: m5, com: [cx5, cy5, cz5], inertia: {ixx: Ixx5, iyy: Iyy5, izz: Izz5}}
  - {name: link6, joint: {name: q6}, dh: {a: 0, alpha: pi/2, d: 0, theta: 0}, mass: m6, com: [cx6, cy6, cz6], inertia: {ixx: Ixx6, iyy: Iyy6, izz: Izz6}}
  - {name: link7, joint: {name: q7}, dh: {a: 0, alpha: 0, d: d7, theta: 0}, mass: m7, com: [cx7, cy7, cz7], inertia: {ixx: Ixx7, iyy: Iyy7, izz: Izz7}}
