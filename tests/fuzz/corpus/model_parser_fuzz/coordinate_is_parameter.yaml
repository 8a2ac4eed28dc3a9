# expect: 7:19: coordinate name 'm1' is already a parameter
name: bad
parameters:
  m1: 1
links:
  - name: link1
    joint: {name: m1}
