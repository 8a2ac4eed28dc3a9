# expect: 5:7: the value of parameter 'm2' must be a number
name: bad
parameters:
  m1: 1.0
  m2: m1+1
links:
  - name: link1
    joint: {name: q1}
    mass: m2
