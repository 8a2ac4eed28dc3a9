# expect: 6:11: empty expression
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: ''
