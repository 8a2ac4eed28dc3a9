# expect: 6:11: too large to compute
name: h
links:
  - name: l1
    joint: {name: q1}
    mass: (10^1000)^1000
