# expect: 7:10: com must be a list of 3 values
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    com: [0.5, 0]
