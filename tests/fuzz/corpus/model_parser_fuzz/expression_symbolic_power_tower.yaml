# expect: 8:11: a tower of powers
name: h
parameters:
  a: 2
links:
  - name: l1
    joint: {name: q1}
    mass: a^(a^a)
