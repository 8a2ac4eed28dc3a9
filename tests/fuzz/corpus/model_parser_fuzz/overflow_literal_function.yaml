# expect: 6:11: mass 'exp(10^6)' is not finite at the parameters' values
name: h
links:
  - name: l1
    joint: {name: q1}
    mass: exp(10^6)
