# expect: 4:3: parameter name 'int' is a C++ keyword
name: h
parameters:
  int: 1
links:
  - name: l1
    joint: {name: q1}
    mass: 1
