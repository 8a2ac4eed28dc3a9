# expect: 2:17: unknown name 'gg'
gravity: [0, 0, -gg]
name: bad
links:
  - name: link1
    joint: {name: q1}
