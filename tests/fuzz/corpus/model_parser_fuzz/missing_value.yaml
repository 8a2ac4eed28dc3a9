# expect: 6:5: mass must be a number or an expression
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass:
    com: [0, 0, 0]
