# expect: 9:46: a fixed joint cannot have a spring
name: bad
parameters:
  k: 1
links:
  - name: link1
    joint: {name: q1}
  - name: link2
    joint: {type: fixed, name: weld, spring: {stiffness: k}}
