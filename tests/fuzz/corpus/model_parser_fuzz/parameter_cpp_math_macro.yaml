# expect: 4:3: parameter name 'M_PI' starts with M_
name: h
parameters:
  M_PI: 1
links:
  - name: l1
    joint: {name: q1}
    mass: 1
