# coupled_hand.yaml with every joint free (no mimic): the full tree the coupled
# model is checked against, reduced by the coupling's Jacobian.
name: full_hand
gravity: [0, 0, -g]
parameters:
  g: {value: 9.80665}
links:
  - name: shoulder
    joint: {name: j1, axis: [0.0871557, 0, 0.9961947]}
    origin: {xyz: [0.0123, -0.0047, 0.3345], rpy: [0.0123, -0.0211, 0.4037]}
    mass: 3.8462
    com: [0.0113, -0.0231, 0.1127]
    inertia: {ixx: 0.0412, iyy: 0.0398, izz: 0.0157, ixy: 0.00021, ixz: -0.00113, iyz: 0.00087}
  - name: upper
    joint: {name: j2, axis: [0, 1, 0]}
    origin: {xyz: [0.0211, 0.0352, 0.1603], rpy: [0.0412, 0, -0.0127]}
    mass: 2.1173
    com: [0.2103, 0.0041, -0.0127]
    inertia: {ixx: 0.0031, iyy: 0.0287, izz: 0.0279, ixy: -0.00012, ixz: 0.00031, iyz: 0.00004}
  - name: fore
    joint: {name: j3, axis: [0, 1, 0]}
    origin: {xyz: [0.4012, 0.0031, 0.0113]}
    mass: 1.3127
    com: [0.1874, -0.0023, 0.0061]
    inertia: {ixx: 0.0017, iyy: 0.0163, izz: 0.0158, ixy: 0.00007, ixz: -0.00011, iyz: 0.00002}
  - name: palm
    joint: {name: wrist, axis: [0.0312, -0.0124, 0.9994]}
    origin: {xyz: [0.3817, -0.0012, 0.0043], rpy: [0, pi/2, 0]}
    mass: 0.7314
    com: [0.0021, 0.0007, 0.0412]
    inertia: {ixx: 0.00121, iyy: 0.00127, izz: 0.00058, ixy: 0.000011, ixz: 0, iyz: -0.000007}
  - name: finger_left
    parent: palm
    joint: {name: left, type: prismatic, axis: [0, 1, 0]}
    origin: {xyz: [0, 0.0103, 0.0584]}
    mass: 0.0152
    com: [0, 0.0152, 0.0218]
    inertia: {ixx: 2.375e-6, iyy: 2.375e-6, izz: 7.5e-7}
  - name: finger_right
    parent: palm
    joint: {name: right, type: prismatic, axis: [0, 1, 0]}
    origin: {xyz: [0, -0.0103, 0.0584], rpy: [0, 0, pi]}
    mass: 0.0149
    com: [0, 0.0148, 0.0221]
    inertia: {ixx: 2.31e-6, iyy: 2.29e-6, izz: 7.3e-7}
  - name: tip_a
    parent: finger_right
    joint: {name: ta, axis: [1, 0, 0]}
    origin: {xyz: [0, 0.0197, 0.0412]}
    mass: 0.0043
    com: [0.0011, 0.0023, 0.0087]
    inertia: {ixx: 3.1e-7, iyy: 2.9e-7, izz: 1.2e-7}
  - name: tip_b
    parent: tip_a
    joint: {name: tb, axis: [0.6, 0.8, 0]}
    origin: {xyz: [0.0013, 0.0041, 0.0183]}
    mass: 0.0021
    com: [0.0004, 0.0011, 0.0052]
    inertia: {ixx: 1.1e-7, iyy: 1.3e-7, izz: 0.6e-7}
