# expect: 3:29: allow_inconsistent_inertia must be true or false, not 'sometimes'
name: bad
allow_inconsistent_inertia: sometimes
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    inertia: {ixx: 1, iyy: 1, izz: 3}
