# expect: 4:3: parameter name 't' is reserved
name: bad
parameters:
  t: 1
links:
  - name: link1
    joint: {name: q1}
