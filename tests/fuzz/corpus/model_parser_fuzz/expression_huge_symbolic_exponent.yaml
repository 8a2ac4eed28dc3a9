# expect: 8:11: an exponent beyond 1000
name: h
parameters:
  a: 2
links:
  - name: l1
    joint: {name: q1}
    mass: ((1+a)^1000)^1000
