# expect: 8:11: mass '1/(a-1)' cannot be evaluated at the parameters' values (division by zero)
name: h
parameters:
  a: 1
links:
  - name: l1
    joint: {name: q1}
    mass: 1/(a-1)
