# expect: 3:1: unknown key 'gravty' in the model
name: bad
gravty: [0, 0, -9.81]
links:
  - name: link1
    joint: {name: q1}
