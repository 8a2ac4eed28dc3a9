# expect: 5:29: 'axis' is not given
name: bad
links:
  - name: link1
    joint: {name: q1, axis: [0, 0, 1]}
    dh: {a: 1, alpha: 0, d: 0, theta: 0}
