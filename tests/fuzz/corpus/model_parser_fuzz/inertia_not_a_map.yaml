# expect: 7:14: inertia must be a mapping
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    inertia: 0.1
