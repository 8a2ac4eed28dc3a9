# expect: 2:10: gravity must be a list of 3 values
gravity: [0, -9.81]
name: bad
links:
  - name: link1
    joint: {name: q1}
