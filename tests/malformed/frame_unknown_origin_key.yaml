# expect: 7:58: unknown key 'xzy' in origin
name: bad
links:
  - name: link1
    joint: {name: q1}
frames:
  - {name: tool, parent: link1, origin: {xyz: [0, 0, 1], xzy: [1, 0, 0]}}
