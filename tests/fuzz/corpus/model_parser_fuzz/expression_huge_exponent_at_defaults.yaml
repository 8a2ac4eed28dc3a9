# expect: 9:11: an exponent beyond 1000 in size at the parameters' values
name: bad
parameters:
  l: 0.5
links:
  - name: link1
    joint: {name: q1}
    com: [0, 0, 0]
    mass: 7^(l^-115)
