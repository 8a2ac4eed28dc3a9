# expect: 6:30: unknown key 'rot' in origin
name: bad
links:
  - name: link1
    joint: {name: q1}
    origin: {xyz: [0, 0, 0], rot: [0, 0, 0]}
