# expect: 4:3: parameter name 'errno' is a macro
name: h
parameters:
  errno: 1
links:
  - name: l1
    joint: {name: q1}
    mass: 1
