# expect: 7:33: unknown key 'mass' in a frame
name: bad
links:
  - name: link1
    joint: {name: q1}
frames:
  - {name: tool, parent: link1, mass: 1}
