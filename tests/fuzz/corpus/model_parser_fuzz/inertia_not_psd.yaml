# expect: 7:14: inertia of link 'link1' is not positive semi-definite: principal moments -1, 1, 3, and -1 < 0 (no principal moment may be negative)
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 2}
