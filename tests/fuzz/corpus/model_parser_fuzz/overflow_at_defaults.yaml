# expect: 8:11: mass 'exp(a)' is not finite at the parameters' values
name: h
parameters:
  a: 10^6
links:
  - name: l1
    joint: {name: q1}
    mass: exp(a)
