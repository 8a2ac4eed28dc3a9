# expect: 4:5: link 1 has no 'name'
name: bad
links:
  - joint: {name: q1}
    mass: 1
