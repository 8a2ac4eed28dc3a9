# expect: 5:23: unknown key 'axes' in a joint
name: bad
links:
  - name: link1
    joint: {name: q1, axes: [0, 0, 1]}
