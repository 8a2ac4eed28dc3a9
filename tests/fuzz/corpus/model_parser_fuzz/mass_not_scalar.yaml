# expect: 6:11: mass must be a number or an expression
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: [1]
