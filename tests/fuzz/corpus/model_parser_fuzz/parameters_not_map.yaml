# expect: 3:13: parameters must be a mapping
name: bad
parameters: [m1, m2]
links:
  - name: link1
    joint: {name: q1}
