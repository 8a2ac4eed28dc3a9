# A CAD-like model on which the generated C++ once differed from run to run: GiNaC
# stores the spring's (s3 - rest2)^2 with either sign of its base (its hash order),
# and the code's temporary followed it. Also: a continuous and a passive joint, sign
# friction, a parameter without a value, a tool frame.
name: feat5
title: "feature mix: continuous/passive/sign friction"
gravity: [0.0436271234*gm, -0.2*gm, -0.9788*gm]
parameters:
  gm: {value: 9.80665, doc: 'gravity magnitude'}
  rest2: {doc: 'no default'}
  kk: 12.5
  Jm: 3.3e-5
  fc3: 0.35
  lc: sqrt(2)/20
links:
  - name: base_yaw
    joint: {name: q1, type: continuous, axis: [0.0436271234, 0.0123, 0.99897], friction: {viscous: 0.2, coulomb: 0.1, model: sign}}
    origin: {xyz: [0, 0, 0.1], rpy: [0, pi/7, 0]}
    mass: 2.5
    com: [lc, 0.01, 0.05]
    inertia: {ixx: 0.02, iyy: 0.025, izz: 0.03, ixy: -0.002, ixz: 0.001, iyz: 0.0015}
  - name: upper
    joint: {name: q2, axis: [0, 1, 0], spring: kk, rotor: {inertia: Jm, gear_ratio: -80}}
    origin: {xyz: [0.05, 0, 0.3123456789*cos(pi/7)], rpy: [1.5707963268, -pi/7/2, 0.25]}
    mass: 1.75
    com: [0.3123456789/2, 0, 0.01]
    inertia: {ixx: 0.002, iyy: 0.015, izz: 0.014, ixz: 0.0007}
  - name: slider
    joint: {name: s3, type: prismatic, axis: [0.6, 0.8, 0], spring: {stiffness: 40, rest: rest2}, friction: {viscous: 0.5, coulomb: fc3, model: sign}}
    origin: {xyz: [0.3123456789, 0, 0], rpy: [0.1, 0.2, 0.3]}
    mass: 0.9
    com: [0.02, 0.03, -0.01]
    inertia: {ixx: 0.001, iyy: 0.0012, izz: 0.0009, ixy: 0.0001}
  - name: pole
    joint: {name: q4, axis: [1, 1, 1], actuated: false, damping: 0.01}
    origin: {xyz: [0.1, 0, 0], rpy: [-3.1415926536, 0, 0.7]}
    mass: 0.4
    com: [0, 0, 0.25]
    inertia: {ixx: 0.008, iyy: 0.008, izz: 0.0002}
  - name: flange
    joint: {type: fixed}
    origin: {xyz: [0, 0, 0.5], rpy: [0, 0, 1.5707963268]}
    mass: 0.2
    com: [0.01, 0, 0.02]
    inertia: {ixx: 0.0001, iyy: 0.0001, izz: 0.00015}
  - name: wrist
    joint: {name: q5, axis: [0, 0, -1], friction: {coulomb: 0.05}}
    origin: {xyz: [0, 0.02, 0.03]}
    mass: 0.3
    com: [0, 0.01, 0.04]
    inertia: {ixx: 0.0003, iyy: 0.0003, izz: 0.0002, iyz: -0.00002}
frames:
  - {name: tcp, parent: wrist, origin: {xyz: [0, 0, 0.3123456789/4], rpy: [pi/7, 0, 0]}}
