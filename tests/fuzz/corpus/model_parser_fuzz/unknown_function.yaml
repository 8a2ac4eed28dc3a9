# expect: 7:11: unknown function 'cosh'
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    com: [cosh(1), 0, 0]
