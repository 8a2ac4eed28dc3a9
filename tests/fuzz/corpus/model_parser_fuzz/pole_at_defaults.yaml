# expect: 8:11: mass 'tan(a)' cannot be evaluated at the parameters' values
name: h
parameters:
  a: pi/2
links:
  - name: l1
    joint: {name: q1}
    mass: tan(a)
