# expect: 4:3: parameter name 'm-1' is not an identifier
name: bad
parameters:
  m-1: 1
links:
  - name: link1
    joint: {name: q1}
