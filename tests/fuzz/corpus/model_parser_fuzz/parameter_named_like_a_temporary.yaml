# expect: 4:3: parameter name '_c0' starts with '_' and a letter
name: h
parameters:
  _c0: 1
links:
  - name: l1
    joint: {name: q1}
    mass: 1
