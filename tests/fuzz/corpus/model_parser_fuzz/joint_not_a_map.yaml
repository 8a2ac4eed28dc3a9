# expect: 5:12: joint must be a mapping
name: bad
links:
  - name: link1
    joint: revolute
