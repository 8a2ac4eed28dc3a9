# expect: 5:3: duplicate parameter 'm1'
name: bad
parameters:
  m1: 1.0
  m1: 2.0
links:
  - name: link1
    joint: {name: q1}
    mass: m1
