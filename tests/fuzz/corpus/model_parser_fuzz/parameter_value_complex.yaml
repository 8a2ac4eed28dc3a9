# expect: 4:6: is not a real number
name: bad
parameters:
  g: sqrt(-1)
links:
  - name: link1
    joint: {name: q1}
