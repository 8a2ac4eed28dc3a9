# expect: 5:59: the friction smoothing must be positive
name: bad
links:
  - name: link1
    joint: {name: q1, friction: {coulomb: 0.5, smoothing: 0}}
