# expect: 2:7: the model name 'Eigen' is a name the generated C++ uses itself
name: Eigen
links:
  - name: l1
    joint: {name: q1}
    mass: 1
