# expect: 4:3: the model has no moving joint
name: bad
links:
  - name: link1
    joint: {type: fixed}
  - name: link2
    joint: {type: fixed}
