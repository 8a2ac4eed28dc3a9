# expect: 6:11: an exponent beyond 1000
name: h
links:
  - name: l1
    joint: {name: q1}
    mass: 10^(10^10)
