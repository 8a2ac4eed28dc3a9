# expect: 8:12: duplicate frame name 'tool'
name: bad
links:
  - name: link1
    joint: {name: q1}
frames:
  - {name: tool, parent: link1}
  - {name: tool, parent: link1, origin: {xyz: [0, 0, 1]}}
