# expect: 7:12: a fixed joint cannot have a spring or damping
name: bad
links:
  - name: link1
    joint: {name: q1}
  - name: link2
    joint: {type: fixed, damping: 0.1}
