# expect: 7:11: not a finite number
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    com: [.inf, 0, 0]
