# expect: 5:13: comes later in the file (a cycle
name: bad
links:
  - name: link1
    parent: link2
    joint: {name: q1}
  - name: link2
    parent: link1
    joint: {name: q2}
