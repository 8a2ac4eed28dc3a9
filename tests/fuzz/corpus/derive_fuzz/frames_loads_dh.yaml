name: fuzz_seed
title: "A seed with every section: dh, mdh, frames, loads, springs, damping, passive joints"
gravity: [0, 0, -g]
parameters:
  m1: {value: 1.25, doc: 'mass of link 1'}
  a1: 0.35
  k: 12.5
  g: 9.81
links:
  - name: l1
    dh: {a: a1, alpha: pi/2, d: 0.1, theta: 0}
    joint: {name: q1, type: revolute, spring: {stiffness: k, rest: 0.1}, damping: 0.05}
    mass: m1
    com: [-a1/2, 0, 0]
    inertia: {ixx: 0.01, iyy: 0.02, izz: 0.02, ixy: 0.001}
  - name: l2
    mdh: {a: 0.2, alpha: 0, d: 0, theta: 0}
    joint: {name: s2, type: prismatic, actuated: false}
    mass: 0.5
frames:
  - {name: tool, parent: l2, origin: {xyz: [0.1, 0, 0], rpy: [0, 0, 1.5707963268]}}
loads:
  - {link: l2, force: [0, 0, -1.5], at: [0.05, 0, 0], axes: base}
