# expect: 7:31: unknown key 'izx' in inertia
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    inertia: {ixx: 1, iyy: 1, izx: 0}
