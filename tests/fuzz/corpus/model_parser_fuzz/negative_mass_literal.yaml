# expect: 6:11: negative mass
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: -0.5
