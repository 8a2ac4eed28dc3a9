# expect: 4:5: gives more than one of origin, dh, mdh
name: bad
links:
  - name: link1
    joint: {name: q1}
    origin: {xyz: [0, 0, 0]}
    dh: {a: 1, alpha: 0, d: 0, theta: 0}
