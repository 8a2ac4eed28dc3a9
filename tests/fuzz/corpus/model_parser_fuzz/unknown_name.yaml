# expect: 8:11: unknown name 'm9'
name: bad
parameters:
  m1: 1.0
links:
  - name: link1
    joint: {name: q1}
    mass: m9
