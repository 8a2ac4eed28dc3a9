# expect: 5:12: joint of link 'link1' has no 'name'
name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 1]}
