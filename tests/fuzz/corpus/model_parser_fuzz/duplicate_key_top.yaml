# expect: 6:1: duplicate key 'name' in the model
name: bad
links:
  - name: link1
    joint: {name: q1}
name: again
