# expect: 5:31: spring has no 'stiffness'
name: bad
links:
  - name: link1
    joint: {name: q1, spring: {rest: 0}}
