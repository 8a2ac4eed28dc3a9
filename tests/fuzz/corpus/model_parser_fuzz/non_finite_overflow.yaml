# expect: 6:11: not a finite number
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1e400
