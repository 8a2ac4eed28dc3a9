# expect: 8:11: mass 'sqrt(a)' is not a real number at the parameters' values
name: h
parameters:
  a: -1
links:
  - name: l1
    joint: {name: q1}
    mass: sqrt(a)
