# expect: 8:20: unknown name 'q1'
name: bad
links:
  - name: link1
    joint: {name: q1}
  - name: link2
    joint: {name: q2}
    origin: {xyz: [q1, 0, 0]}
