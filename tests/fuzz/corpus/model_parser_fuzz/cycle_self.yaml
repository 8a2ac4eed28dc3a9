# expect: 5:13: is its own parent
name: bad
links:
  - name: link1
    parent: link1
    joint: {name: q1}
