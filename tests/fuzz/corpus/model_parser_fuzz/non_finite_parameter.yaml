# expect: 4:6: not a finite number
name: bad
parameters:
  g: .nan
links:
  - name: link1
    joint: {name: q1}
