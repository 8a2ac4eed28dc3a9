# expect: 6:9: YAML syntax
name: bad
links:
  - name: link1
    joint: {name: q1
    mass: 1
