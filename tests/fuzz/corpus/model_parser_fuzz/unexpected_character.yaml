# expect: 6:11: unexpected character '$'
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 2 $ 3
