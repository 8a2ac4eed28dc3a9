# expect: 7:14: is not positive semi-definite
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 2}
