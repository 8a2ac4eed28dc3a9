# expect: 5:40: negative rotor inertia
name: bad
links:
  - name: link1
    joint: {name: q1, rotor: {inertia: -0.001, gear_ratio: 50}}
