# expect: 7:33: an axis component must be a number
name: bad
parameters:
  a: 1
links:
  - name: link1
    joint: {name: q1, axis: [0, a, 0]}
