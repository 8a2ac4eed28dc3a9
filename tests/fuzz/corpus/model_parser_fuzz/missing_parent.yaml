# expect: 8:13: parent 'link7' does not exist
name: bad
links:
  - name: link1
    joint: {name: q1}
  - name: link2
    joint: {name: q2}
    parent: link7
