# expect: 4:11: duplicate link name 'base'
name: bad
links:
  - name: base
    joint: {name: q1}
