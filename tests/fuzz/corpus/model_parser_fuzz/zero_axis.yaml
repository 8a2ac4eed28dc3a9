# expect: 5:29: the joint axis is zero
name: bad
links:
  - name: link1
    joint: {name: q1, axis: [0, 0, 0]}
