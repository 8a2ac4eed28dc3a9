# expect: 7:11: cannot parse expression '7^7777777777(^1'
name: bad
links:
  - name: link1
    joint: {name: q1}
    com: [0, 0, 0]
    mass: 7^7777777777(^1
