# The planar 2R arm of the lecture with external loads: a force (Fx, Fy) in base
# axes at the tip, a torque Nz on link 1 and a follower force Fn normal to link 2
# at its end (link axes). By virtual work Q = J^T F:
#   Q1 = -Fx (L1 S1 + L2 S12) + Fy (L1 C1 + L2 C12) + Nz + Fn (L1 C2 + L2)
#   Q2 = -Fx L2 S12 + Fy L2 C12 + Fn L2
name: two_link_tip_force
title: Planar 2R arm with a tip force, a torque and a follower force
gravity: [0, -g, 0]
parameters: {m1: 1, m2: 1, L1: 1, L2: 0.8, g: 9.81, Fx: 2, Fy: -3, Nz: 0.5, Fn: 1.5}
links:
  - name: link1
    joint: {name: theta1, type: revolute, axis: [0, 0, 1]}
    mass: m1
    com: [L1/2, 0, 0]
    inertia: {izz: m1*L1^2/12}
  - name: link2
    joint: {name: theta2, type: revolute, axis: [0, 0, 1]}
    origin: {xyz: [L1, 0, 0]}
    mass: m2
    com: [L2/2, 0, 0]
    inertia: {izz: m2*L2^2/12}
loads:
  - {link: link2, force: [Fx, Fy, 0], at: [L2, 0, 0]}
  - {link: link1, torque: [0, 0, Nz]}
  - {link: link2, force: [0, Fn, 0], at: [L2, 0, 0], axes: link}
