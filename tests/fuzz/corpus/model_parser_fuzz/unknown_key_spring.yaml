# expect: 7:46: unknown key 'preload' in a spring
name: bad
parameters:
  k: 1
links:
  - name: link1
    joint: {name: q1, spring: {stiffness: k, preload: 0}}
