# The three-link articulated (elbow) arm in standard Denavit-Hartenberg form
# (Spong, Hutchinson and Vidyasagar, Robot Modeling and Control, the elbow
# manipulator): a waist about the vertical, shoulder and elbow about parallel
# horizontal axes; links 2 and 3 as point masses at lc2 and lc3 from their joints.
name: elbow_arm
title: Articulated (elbow) RRR arm
gravity: [0, 0, -g]
parameters: {m1: 3, m2: 2, m3: 1, d1: 0.5, a2: 0.4318, a3: 0.4331, lc2: 0.2159, lc3: 0.2166, I1: 0.15, g: 9.81}
links:
  - name: waist
    joint: {name: theta1}
    dh: {a: 0, alpha: pi/2, d: d1, theta: 0}
    mass: m1
    inertia: {ixx: I1, iyy: I1, izz: I1}
  - name: upper_arm
    joint: {name: theta2}
    dh: {a: a2, alpha: 0, d: 0, theta: 0}
    mass: m2
    com: [lc2 - a2, 0, 0]
  - name: forearm
    joint: {name: theta3}
    dh: {a: a3, alpha: 0, d: 0, theta: 0}
    mass: m3
    com: [lc3 - a3, 0, 0]
