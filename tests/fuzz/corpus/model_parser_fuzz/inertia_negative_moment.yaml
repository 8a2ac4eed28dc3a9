# expect: 7:14: is not positive semi-definite: principal moments -1, 1, 1, and -1 < 0
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    inertia: {ixx: -1, iyy: 1, izz: 1}
