# expect: 6:11: division by zero
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1/0
