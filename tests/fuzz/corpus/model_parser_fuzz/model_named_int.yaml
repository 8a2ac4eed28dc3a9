# expect: 2:7: the model name 'int' is a C++ keyword
name: int
links:
  - name: l1
    joint: {name: q1}
    mass: 1
